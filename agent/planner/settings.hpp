#pragma once
// Settings of the evolutionary path planner. PlannerFields() gives every field's unit, range,
// default and meaning; ValidatePlannerSettings enforces the ranges (the agent configuration sets
// the planner's fields).

#include <span>
#include <string>

#include "common/input_error.hpp"  // ValidatePlannerSettings throws it

namespace pe::planner {

struct PlannerSettings {
  // Population and path size.
  int population = 16;        // [2, 256] paths kept
  int max_knots = 24;         // [3, 32] knots per path, start and goal included
  int initial_knots_max = 3;  // [0, 8] random interior knots of an initial path

  // Evaluation F = sum seg lengths + C * C_w + (sum arc lengths) * A_w (+ behaviour terms).
  double collision_weight = 10.0;   // C_w [0, 1e6] metres-equivalent per collision
  double arc_weight = 0.02;         // A_w [-100, 100] per metre of apex arc
  double penetration_weight = 1.0;  // P_w [0, 1e6] per metre inside obstacles (colliding paths)
  int flee_knots = 2;               // [1, 8] knots the flee (early turn) term looks at

  // Footprint check: extra clearance beyond the robot's exact sweep [m], [0, 0.2].
  double clearance_margin_m = 0.05;

  // Operators.
  double small_step_m = 0.05;           // [1e-4, 2] sigma of a small knot perturbation
  double large_step_m = 0.6;            // [1e-3, 20] sigma of a large knot perturbation
  double insert_offset_m = 0.3;         // [0, 20] sigma of an inserted knot's sideways offset
  double min_knot_spacing_m = 0.05;     // [0, 2] no knot is inserted into a shorter segment
  double repair_step_m = 0.1;           // [1e-3, 5] first push beyond the needed clearance
  double repair_growth = 1.5;           // [1, 10] a remembered repair pushes this much further
  double repair_memory_radius_m = 1.5;  // [0, 50] a new collision this close reuses the memory

  // Adaptive operator choice (EP/N style credit).
  double credit_decay = 0.98;        // [0, 1) per use of the operator
  double min_op_probability = 0.03;  // [0, 0.09] floor of each of the 10 operators chosen by credit
  double walk_probability = 0.01;    // [0, 0.5] share of cycles that build a path by a walk

  // Diversity (niches): two paths whose sample points (kNicheSamples, equally spaced along each)
  // all lie within niche_radius_m of each other's are one niche, i.e. very likely one way round the
  // obstacles. A child replaces the worst of its own niche, so other ways round are not crowded
  // out; a feasible child of a new way round takes the slot of a path that a better one of its
  // niche makes redundant. 0 switches niching off (replace the global worst).
  double niche_radius_m = 1.0;  // [0, 20]

  // Following the robot and switching paths.
  double knot_reached_m = 0.1;      // [0, 5] a knot this close to the robot is dropped
  double switch_heading_rad = 0.1;  // [0, pi] first-segment turn that counts as a jerk
  double switch_margin_m = 1.0;     // [0, 100] a jerky switch must gain at least this much F

  // Route seeding (grid_route.hpp): while no path held is feasible, a grid route to the goal is
  // searched every route_interval_cycles cycles (and at once for a new goal) and joins the
  // population. [0, 1000000]; 0 switches it off.
  int route_interval_cycles = 200;
  // A first segment up to this long may be driven backwards when the robot cannot turn onto it
  // where it stands (the way back out of a pocket too narrow to turn in) [m], [0, 5]; 0: never.
  double max_reverse_m = 1.0;
  // When the robot cannot turn onto the best path where it stands, spots on the line of its
  // heading up to this far (ahead, and behind up to max_reverse_m) are tried as a new first knot,
  // every start_escape_step_m [m], [0, 5]; 0: never.
  double start_escape_m = 1.0;
  double start_escape_step_m = 0.05;  // [0.01, 1] [m]
};

// One planner setting: its name (the YAML key under planner.), the paper's symbol, unit, range,
// default and meaning. This table is the one definition that loading, printing, validation and the
// table of docs/DESIGN.md section 11.7 come from (agent/settings_schema.hpp joins it to the agent's
// own settings); the default must equal the field's initializer above (tested).
struct PlannerField {
  const char* name;
  const char* symbol;                      // the paper's name ("C_w"), or ""
  const char* unit;                        // "m", "paths", ...; "" for a pure number
  int PlannerSettings::*int_member;        // exactly one of the two members is set
  double PlannerSettings::*double_member;  //
  double min;
  double max;
  bool max_open;  // the range excludes max (credit_decay: [0, 1))
  double default_value;
  const char* meaning;

  bool InRange(double v) const { return v >= min && (max_open ? v < max : v <= max); }
  double Get(const PlannerSettings& s) const {
    return int_member ? s.*int_member : s.*double_member;
  }
};
std::span<const PlannerField> PlannerFields();

// Throws InputError("<where>: <field>: ...") when a field is out of range.
void ValidatePlannerSettings(const PlannerSettings& s, const std::string& where = "planner");

}  // namespace pe::planner

#include "agent/planner/settings.hpp"

#include <sstream>

#include "common/geometry.hpp"
#include "common/input_error.hpp"

namespace pe::planner {
namespace {

using S = PlannerSettings;

// In the order the agent configuration prints them (integers first, as before the table had
// meanings), so that --print-config output stays as it was.
constexpr PlannerField kFields[] = {
    {"population", "", "paths", &S::population, nullptr, 2, 256, false, 16, "paths kept"},
    {"max_knots", "", "knots", &S::max_knots, nullptr, 3, 32, false, 24,
     "knots per path incl. start and goal"},
    {"initial_knots_max", "", "knots", &S::initial_knots_max, nullptr, 0, 8, false, 3,
     "random interior knots of an initial path"},
    {"flee_knots", "", "knots", &S::flee_knots, nullptr, 1, 8, false, 2,
     "knots the flee term looks at"},
    {"route_interval_cycles", "", "cycles", &S::route_interval_cycles, nullptr, 0, 1000000, false,
     200, "cycles between grid route searches while no path held is feasible (0: off)"},
    {"collision_weight", "C_w", "m", nullptr, &S::collision_weight, 0, 1e6, false, 10.0,
     "F added per collision"},
    {"arc_weight", "A_w", "", nullptr, &S::arc_weight, -100, 100, false, 0.02,
     "F per metre of apex arc"},
    {"penetration_weight", "P_w", "", nullptr, &S::penetration_weight, 0, 1e6, false, 1.0,
     "F per metre inside obstacles (colliding paths)"},
    {"clearance_margin_m", "", "m", nullptr, &S::clearance_margin_m, 0, 0.2, false, 0.05,
     "room kept beyond the robot's exact swept footprint (path following cuts corners by about "
     "this much)"},
    {"small_step_m", "", "m", nullptr, &S::small_step_m, 1e-4, 2, false, 0.05,
     "σ of a small knot perturbation"},
    {"large_step_m", "", "m", nullptr, &S::large_step_m, 1e-3, 20, false, 0.6,
     "σ of a large knot perturbation"},
    {"insert_offset_m", "", "m", nullptr, &S::insert_offset_m, 0, 20, false, 0.3,
     "σ of an inserted knot's sideways offset"},
    {"min_knot_spacing_m", "", "m", nullptr, &S::min_knot_spacing_m, 0, 2, false, 0.05,
     "no knot is inserted into a shorter segment"},
    {"repair_step_m", "", "m", nullptr, &S::repair_step_m, 1e-3, 5, false, 0.1,
     "first push beyond the needed clearance"},
    {"repair_growth", "", "", nullptr, &S::repair_growth, 1, 10, false, 1.5,
     "a remembered repair pushes this much further"},
    {"repair_memory_radius_m", "", "m", nullptr, &S::repair_memory_radius_m, 0, 50, false, 1.5,
     "a collision this close to a remembered one reuses its repair"},
    {"credit_decay", "", "", nullptr, &S::credit_decay, 0, 1, true, 0.98,
     "operator credit decay per use"},
    {"min_op_probability", "", "", nullptr, &S::min_op_probability, 0, 0.09, false, 0.03,
     "floor of each of the 10 operators chosen by credit"},
    {"walk_probability", "", "", nullptr, &S::walk_probability, 0, 0.5, false, 0.01,
     "share of cycles that build a path by a walk"},
    {"niche_radius_m", "", "m", nullptr, &S::niche_radius_m, 0, 20, false, 1.0,
     "paths whose sample points all lie this close are one niche (0: no niching)"},
    {"knot_reached_m", "", "m", nullptr, &S::knot_reached_m, 0, 5, false, 0.1,
     "a knot this close to the robot drops out"},
    {"switch_heading_rad", "", "rad", nullptr, &S::switch_heading_rad, 0, kPi, false, 0.1,
     "first-segment turn that counts as a jerky switch"},
    {"switch_margin_m", "", "m", nullptr, &S::switch_margin_m, 0, 100, false, 1.0,
     "F a jerky switch must gain (5 cm sent robots back and forth between two ways round of "
     "about equal length)"},
    {"max_reverse_m", "", "m", nullptr, &S::max_reverse_m, 0, 5, false, 1.0,
     "longest first segment driven backwards when the robot cannot turn onto it (0: never)"},
    {"start_escape_m", "", "m", nullptr, &S::start_escape_m, 0, 5, false, 1.0,
     "when the robot cannot turn onto the best path where it stands, spots this far along its "
     "heading (ahead; behind up to max_reverse_m) are tried as a new first knot (0: never)"},
    {"start_escape_step_m", "", "m", nullptr, &S::start_escape_step_m, 0.01, 1, false, 0.05,
     "spacing of those spots"},
};

}  // namespace

std::span<const PlannerField> PlannerFields() { return kFields; }

void ValidatePlannerSettings(const PlannerSettings& s, const std::string& where) {
  for (const PlannerField& f : kFields) {
    const double v = f.Get(s);
    if (f.InRange(v)) continue;
    std::ostringstream msg;
    msg << where << ": " << f.name << ": value " << v << " is outside [" << f.min << ", " << f.max
        << (f.max_open ? ")" : "]");
    throw InputError(msg.str());
  }
}

}  // namespace pe::planner

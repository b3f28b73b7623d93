#include "agent/planner/settings.hpp"

#include <sstream>

#include "common/geometry.hpp"
#include "common/input_error.hpp"

namespace pe::planner {
namespace {

using IntField = PlannerIntField;
using DoubleField = PlannerDoubleField;

constexpr IntField kIntFields[] = {
    {"population", &PlannerSettings::population, 2, 256},
    {"max_knots", &PlannerSettings::max_knots, 3, 32},
    {"initial_knots_max", &PlannerSettings::initial_knots_max, 0, 8},
    {"flee_knots", &PlannerSettings::flee_knots, 1, 8},
    {"route_interval_cycles", &PlannerSettings::route_interval_cycles, 0, 1000000},
};

const DoubleField kDoubleFields[] = {
    {"collision_weight", &PlannerSettings::collision_weight, 0.0, 1e6},
    {"arc_weight", &PlannerSettings::arc_weight, -100.0, 100.0},
    {"penetration_weight", &PlannerSettings::penetration_weight, 0.0, 1e6},
    {"clearance_margin_m", &PlannerSettings::clearance_margin_m, 0.0, 0.2},
    {"small_step_m", &PlannerSettings::small_step_m, 1e-4, 2.0},
    {"large_step_m", &PlannerSettings::large_step_m, 1e-3, 20.0},
    {"insert_offset_m", &PlannerSettings::insert_offset_m, 0.0, 20.0},
    {"min_knot_spacing_m", &PlannerSettings::min_knot_spacing_m, 0.0, 2.0},
    {"repair_step_m", &PlannerSettings::repair_step_m, 1e-3, 5.0},
    {"repair_growth", &PlannerSettings::repair_growth, 1.0, 10.0},
    {"repair_memory_radius_m", &PlannerSettings::repair_memory_radius_m, 0.0, 50.0},
    {"credit_decay", &PlannerSettings::credit_decay, 0.0, 0.999999},
    {"min_op_probability", &PlannerSettings::min_op_probability, 0.0, 0.09},
    {"walk_probability", &PlannerSettings::walk_probability, 0.0, 0.5},
    {"niche_radius_m", &PlannerSettings::niche_radius_m, 0.0, 20.0},
    {"knot_reached_m", &PlannerSettings::knot_reached_m, 0.0, 5.0},
    {"switch_heading_rad", &PlannerSettings::switch_heading_rad, 0.0, kPi},
    {"switch_margin_m", &PlannerSettings::switch_margin_m, 0.0, 100.0},
    {"max_reverse_m", &PlannerSettings::max_reverse_m, 0.0, 5.0},
    {"start_escape_m", &PlannerSettings::start_escape_m, 0.0, 5.0},
    {"start_escape_step_m", &PlannerSettings::start_escape_step_m, 0.01, 1.0},
};

}  // namespace

std::span<const PlannerIntField> PlannerIntFields() { return kIntFields; }
std::span<const PlannerDoubleField> PlannerDoubleFields() { return kDoubleFields; }

void ValidatePlannerSettings(const PlannerSettings& s, const std::string& where) {
  const auto fail = [&](const char* name, double v, double lo, double hi) {
    std::ostringstream msg;
    msg << where << ": " << name << ": value " << v << " is outside [" << lo << ", " << hi << "]";
    throw InputError(msg.str());
  };
  for (const IntField& f : kIntFields) {
    const int v = s.*f.member;
    if (v < f.min || v > f.max) fail(f.name, v, f.min, f.max);
  }
  for (const DoubleField& f : kDoubleFields) {
    const double v = s.*f.member;
    if (!(v >= f.min && v <= f.max)) fail(f.name, v, f.min, f.max);
  }
}

}  // namespace pe::planner

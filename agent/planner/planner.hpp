#pragma once
// The anytime evolutionary path planner (paper section II; EP/N, RAMP): a population of paths in
// the continuous plane, improved one child per planning cycle, evaluated against the agent's own
// belief map (unknown = free). The best path is always available to motor control.
//
// Use (one planner per agent, single-threaded):
//   Planner planner(settings, robot_shape, seed);
//   planner.SetGoal(goal);                        // any time; retargets the population
//   each tick:
//     planner.NotifyOccupied(new_occupied_cells);  // cells the mapping task just marked
//     planner.SetStart(odometry_pose);             // knots the robot has passed drop out
//     planner.RunCycles(belief, 25);               // lockstep: deterministic budget
//     // or planner.RunUntil(belief, [&] { return clock.now() > deadline; });  // real time
//     follow(planner.Best());                      // knots[0] = robot, knots[size-1] = goal
//
// Determinism: the same seed, settings and call sequence give the same paths, bit for bit.

#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/evaluation.hpp"
#include "agent/planner/footprint.hpp"
#include "agent/planner/grid_route.hpp"
#include "agent/planner/operators.hpp"
#include "agent/planner/path.hpp"
#include "agent/planner/settings.hpp"
#include "common/grid.hpp"

namespace pe::planner {

struct PlannerStats {
  std::uint64_t cycles = 0;
  std::uint64_t children_accepted = 0;    // replaced the worst path
  std::uint64_t duplicates_rejected = 0;  // children equal to a path already held
  std::uint64_t niche_replacements = 0;   // accepted children that replaced one of their niche
  std::uint64_t novel_replacements = 0;   // accepted children of a new niche (a redundant slot)
  std::uint64_t best_switches = 0;        // Best() became another path
  std::uint64_t jerky_switches = 0;       // of those, first heading changed > switch_heading_rad
  std::uint64_t switches_held_back = 0;   // better paths not taken because of the hysteresis
  double last_switch_heading_change_rad = 0.0;  // first-segment heading change at the last switch
  std::uint64_t progressive_repairs = 0;        // repairs that pushed a remembered knot further
  std::uint64_t progressive_improvements = 0;   // of those, children better than their parent
  std::uint64_t route_searches = 0;             // grid routes looked for (no feasible path held)
  std::uint64_t routes_seeded = 0;              // of those, routes that joined the population
  std::uint64_t route_cells_expanded = 0;       // the searches' cost: A* cells expanded
  std::uint64_t start_escapes_tried = 0;        // best path blocked at the robot's own turn
  std::uint64_t start_escapes = 0;              // of those, a spot on the heading line joined
  std::array<std::uint64_t, kOpCount> op_uses{};
  std::array<std::uint64_t, kOpCount> op_improvements{};  // child better than its parent
  std::array<double, kOpCount> op_probability{};
  std::uint64_t map_version = 0;
  Evaluator::Counters evaluator;
};

// Points equally spaced along a path (start and goal excluded): what niching compares.
inline constexpr int kNicheSamples = 8;
using Signature = std::array<Vec2, kNicheSamples>;
Signature PathSignature(const Path& path);
// Largest distance between corresponding sample points.
double SignatureDistance(const Signature& a, const Signature& b);

class Planner {
 public:
  // Throws InputError when a setting is out of range.
  Planner(const PlannerSettings& settings, const TriangleShape& robot, std::uint64_t seed);

  // The start node follows the robot: every path's knot 0 becomes the robot's position, its
  // heading is the incoming heading of knot 0, and knots the robot has reached (closer than
  // knot_reached_m) or passed (it is already nearer the following segment) drop out.
  void SetStart(const Pose2& pose);
  // Moves every path's last knot: the population is retargeted, not thrown away.
  void SetGoal(const Vec2& goal);
  // The weighted terms of F; behaviours change weights and add terms at run time.
  Evaluation& evaluation() { return evaluation_; }
  const Evaluation& evaluation() const { return evaluation_; }

  // Belief changes since the last call. Unnotified changes are not seen until InvalidateBelief().
  void NotifyOccupied(std::span<const CellIndex> cells);
  void NotifyFreed(const OccupancyGrid& belief, std::span<const CellIndex> cells);
  void InvalidateBelief() { rebuild_ = true; }

  // Runs planning cycles against `belief` (the same grid, or one of the same geometry, every
  // call). Needs SetStart and SetGoal first; the first call builds the clearance map and the
  // initial random population. While no path held is feasible, a grid route joins it now and then
  // (PlannerSettings::route_interval_cycles).
  void RunCycles(const OccupancyGrid& belief, int cycles);
  // Runs cycles until out_of_time() says stop (checked every 8 cycles).
  void RunUntil(const OccupancyGrid& belief, const std::function<bool()>& out_of_time);

  // Valid after the first Run*: the path motor control follows.
  bool HasPath() const { return !population_.empty(); }
  const Path& Best() const { return population_[best_]; }
  bool BestFeasible() const { return HasPath() && !Best().collides; }
  // True when the last grid route search, for the current goal, found no cell route at all: the
  // goal is walled off on the belief map (and the best path collides).
  bool NoRoute() const { return no_route_; }
  double BestCost() const { return Best().cost; }
  PlannerStats stats() const;

  std::span<const Path> population() const { return population_; }
  const ClearanceMap& clearance() const { return clearance_; }
  const FootprintChecker& checker() const { return checker_; }
  const PlannerSettings& settings() const { return settings_; }

 private:
  void Prepare(const OccupancyGrid& belief);
  void Initialise();
  Path RandomPath();
  void Cycle();
  Op PickOp();
  std::array<double, kOpCount> CreditProbabilities() const;
  int Tournament();
  int Worst() const;
  void ConsiderBest(int candidate);
  void Reevaluate();
  void MaybeSeedRoute();
  // When the robot cannot turn onto the best path where it stands: a copy with a new knot 1 on
  // the line of its heading (ahead, or behind as a reversed segment) joins if it gets out.
  void EscapeStartTurn();
  // Where the child goes (an index), or -1 to drop it.
  int ReplacementFor(const Path& child, const Signature& sig);
  void Store(int slot, const Path& path, const Signature& sig);

  PlannerSettings settings_;
  TriangleShape robot_;
  std::mt19937_64 rng_;
  ClearanceMap clearance_;
  FootprintChecker checker_;
  Evaluator evaluator_;
  Evaluation evaluation_;
  StartFootprint start_footprint_;
  GridRoute route_;
  OperatorContext ctx_;

  Pose2 start_;
  Vec2 goal_ = Vec2::Zero();
  bool has_start_ = false;
  bool has_goal_ = false;
  bool rebuild_ = true;
  bool dirty_ = true;
  std::uint64_t seen_map_version_ = 0;
  std::uint64_t seen_eval_version_ = 0;
  bool route_tried_ = false;  // for route_goal_
  Vec2 route_goal_ = Vec2::Zero();
  std::uint64_t route_cycle_ = 0;  // stats_.cycles at the last search
  bool no_route_ = false;

  std::vector<Path> population_;
  std::vector<Signature> signatures_;  // one per path, for niching
  std::vector<double> distances_;      // SignatureDistance between paths i and k at [i * n + k]
  int best_ = 0;
  Path child_;
  std::array<double, kOpCount> credit_{};
  PlannerStats stats_;
};

}  // namespace pe::planner

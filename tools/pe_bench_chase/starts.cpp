#include "tools/pe_bench_chase/starts.hpp"

#include <cmath>
#include <random>

#include "tools/pe_mapgen/mapgen.hpp"

namespace pe::bench_chase {

StartSampler::StartSampler(const OccupancyGrid& truth, const StartRules& rules)
    : truth_(&truth),
      rules_(rules),
      clearance_(rules.robot.circumradius_m() + rules.margin_m, rules.robot.base_m / 2),
      caster_(truth) {
  clearance_.Rebuild(truth);
}

bool StartSampler::Free(const Pose2& pose) const {
  if (!truth_->ContainsWorld(pose.position())) return false;
  if (clearance_.ClearanceLowerBound(pose.position()) <
      rules_.robot.circumradius_m() + rules_.margin_m) {
    return false;
  }
  return !TriangleHitsOccupied(*truth_, TriangleVertices(pose, rules_.robot));
}

bool StartSampler::InSight(const Vec2& a, const Vec2& b) const {
  const Vec2 v = b - a;
  const double d = v.norm();
  if (d < 1e-9) return true;
  return caster_.Cast(a, v / d, d) >= d - 1e-9;
}

std::vector<std::uint8_t> StartSampler::Reachable(const Vec2& from) const {
  return mapgen::CentroidReachable(*truth_, rules_.robot.circumradius_m(), from);
}

bool StartSampler::GoalOk(const ChaseStart& s, const std::vector<std::uint8_t>& reachable) const {
  const Vec2 away = (s.evader.position() - s.pursuer.position()).normalized();
  const Vec2 to_goal = s.goal - s.evader.position();
  if (to_goal.norm() < rules_.min_goal_m) return false;
  if (away.dot(to_goal.normalized()) < std::cos(rules_.goal_cone_rad) - 1e-12) return false;
  const CellIndex c = truth_->WorldToCell(s.goal);
  return truth_->InBounds(c) && reachable[truth_->Index(c.x, c.y)] != 0;
}

std::optional<ChaseStart> StartSampler::Sample(std::uint64_t seed, double distance_m) const {
  // A local generator per (seed, distance): starts never depend on what was drawn before.
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(std::lround(distance_m * 1e6))};
  std::mt19937_64 rng(seq);
  const Vec2 lo = truth_->origin();
  std::uniform_real_distribution<double> ux(lo.x(), lo.x() + truth_->width_m());
  std::uniform_real_distribution<double> uy(lo.y(), lo.y() + truth_->height_m());
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int t = 0; t < rules_.max_tries; ++t) {
    const Vec2 e(ux(rng), uy(rng));
    const double a = angle(rng);
    const Vec2 p = e + distance_m * Vec2(std::cos(a), std::sin(a));
    // Each faces the other.
    ChaseStart s{{p.x(), p.y(), WrapAngle(a + kPi)}, {e.x(), e.y(), a}, Vec2::Zero()};
    if (!Free(s.evader) || !Free(s.pursuer) || !InSight(p, e)) continue;
    // The goal: uniform over the reachable cells that pass, by rejection from the cone.
    const std::vector<std::uint8_t> reach = Reachable(e);
    std::vector<Vec2> options;
    for (int iy = 0; iy < truth_->height(); ++iy) {
      for (int ix = 0; ix < truth_->width(); ++ix) {
        if (!reach[truth_->Index(ix, iy)]) continue;
        s.goal = truth_->CellCenter(ix, iy);
        if (GoalOk(s, reach)) options.push_back(s.goal);
      }
    }
    if (options.empty()) continue;
    s.goal = options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(rng)];
    return s;
  }
  return std::nullopt;
}

}  // namespace pe::bench_chase

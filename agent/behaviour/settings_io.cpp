#include "agent/behaviour/settings_io.hpp"

namespace pe::behaviour {

SeedSettings LoadSeedSettings(const YamlView& v) {
  SeedSettings s;
  s.num_seeds = v.Int("num_seeds", 1, 4096, s.num_seeds);
  s.rays = v.Int("rays", 4, 3600, s.rays);
  s.max_range_m = v.Double("max_range_m", 1e-3, 100.0, s.max_range_m);
  s.seed_clearance_m = v.Double("seed_clearance_m", 1e-3, 2.0, s.seed_clearance_m);
  s.passage_clearance_m = v.Double("passage_clearance_m", 1e-3, 2.0, s.passage_clearance_m);
  s.start_radius_m = v.Double("start_radius_m", 1e-3, 5.0, s.start_radius_m);
  return s;
}

namespace {

SeedSettings SeedsOf(const YamlView& behaviour) {
  return behaviour.Has("seeds") ? LoadSeedSettings(behaviour.Child("seeds")) : SeedSettings{};
}

}  // namespace

PursuerSettings LoadPursuerSettings(const YamlView& behaviour, std::uint64_t rng_seed) {
  PursuerSettings s;
  s.seeds = SeedsOf(behaviour);
  s.seed = rng_seed;
  if (!behaviour.Has("pursuer")) return s;
  const YamlView v = behaviour.Child("pursuer");
  s.smart.radius_m = v.Double("smart_radius_m", 1e-3, 10.0, s.smart.radius_m);
  s.smart.num_seeds = v.Int("smart_num_seeds", 1, 4096, s.smart.num_seeds);
  s.smart.ring_radius_m = v.Double("smart_ring_radius_m", 1e-3, 10.0, s.smart.ring_radius_m);
  s.smart.ring_points = v.Int("smart_ring_points", 0, 64, s.smart.ring_points);
  PredictionSettings& p = s.prediction;
  p.window_s = v.Double("window_s", 1e-3, 30.0, p.window_s);
  p.min_time_s = v.Double("min_time_s", 1e-3, 10.0, p.min_time_s);
  p.noise_floor_m = v.Double("noise_floor_m", 1e-6, 1.0, p.noise_floor_m);
  p.min_arc_deg = v.Double("min_arc_deg", 1e-3, 180.0, p.min_arc_deg);
  p.min_turn_deg = v.Double("min_turn_deg", 1e-3, 180.0, p.min_turn_deg);
  p.max_radius_m = v.Double("max_radius_m", 1e-3, 1000.0, p.max_radius_m);
  p.stationary_m = v.Double("stationary_m", 1e-6, 1.0, p.stationary_m);
  p.min_leg_points = v.Int("min_leg_points", 2, 100, p.min_leg_points);
  s.rechoose_hz = v.Double("rechoose_hz", 1e-3, 20.0, s.rechoose_hz);
  s.arrive_radius_m = v.Double("arrive_radius_m", 1e-3, 2.0, s.arrive_radius_m);
  s.sight_lost_s = v.Double("sight_lost_s", 0.0, 5.0, s.sight_lost_s);
  s.score_change = v.Double("score_change", 1e-6, 1.0, s.score_change);
  s.keep_margin = v.Double("keep_margin", 0.0, 1.0, s.keep_margin);
  s.unknown_weight = v.Double("unknown_weight", 0.0, 10.0, s.unknown_weight);
  s.explore_min_hop_m = v.Double("explore_min_hop_m", 0.0, 100.0, s.explore_min_hop_m);
  s.smart_seeding_timeout_s =
      v.Double("smart_seeding_timeout_s", 1e-3, 120.0, s.smart_seeding_timeout_s);
  s.random_walk_s = v.Double("random_walk_s", 1e-3, 30.0, s.random_walk_s);
  return s;
}

EvaderSettings LoadEvaderSettings(const YamlView& behaviour, std::uint64_t rng_seed) {
  EvaderSettings s;
  s.seeds = SeedsOf(behaviour);
  s.seed = rng_seed;
  if (!behaviour.Has("evader")) return s;
  const YamlView v = behaviour.Child("evader");
  s.evade_radius_m = v.Double("evade_radius_m", 0.0, 100.0, s.evade_radius_m);
  s.resume_after_s = v.Double("resume_after_s", 1e-3, 120.0, s.resume_after_s);
  s.sight_lost_s = v.Double("sight_lost_s", 0.0, 5.0, s.sight_lost_s);
  s.rechoose_hz = v.Double("rechoose_hz", 1e-3, 20.0, s.rechoose_hz);
  s.score_change = v.Double("score_change", 1e-6, 1.0, s.score_change);
  s.keep_margin = v.Double("keep_margin", 0.0, 1.0, s.keep_margin);
  s.random_walk_s = v.Double("random_walk_s", 1e-3, 30.0, s.random_walk_s);
  return s;
}

}  // namespace pe::behaviour

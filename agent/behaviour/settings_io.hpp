#pragma once
// Reading the behaviour settings from a YAML mapping (for example the `behaviour:` block of an
// agent configuration). Every key is optional and falls back to the default in the settings
// structs; a present key out of its range throws InputError naming the file and field.
//
//   seeds: {num_seeds, rays, max_range_m, seed_clearance_m, passage_clearance_m, start_radius_m}
//   pursuer: {smart_radius_m, smart_num_seeds, smart_ring_radius_m, smart_ring_points,
//             window_s, min_time_s, noise_floor_m, min_arc_deg, min_turn_deg, max_radius_m,
//             stationary_m, min_leg_points, rechoose_hz, arrive_radius_m, sight_lost_s,
//             score_change, keep_margin, smart_seeding_timeout_s, random_walk_s,
//             unknown_weight, explore_min_hop_m}
//   evader: {evade_radius_m, resume_after_s, sight_lost_s, rechoose_hz, score_change,
//            keep_margin, random_walk_s}
// The RNG seed is not read here: the agent passes its own (configuration `seed`).

#include "agent/behaviour/evader.hpp"
#include "agent/behaviour/pursuer.hpp"
#include "common/yaml_fields.hpp"

namespace pe::behaviour {

SeedSettings LoadSeedSettings(const YamlView& seeds);
// `behaviour` holds the optional `seeds` and `pursuer` mappings.
PursuerSettings LoadPursuerSettings(const YamlView& behaviour, std::uint64_t rng_seed);
// `behaviour` holds the optional `seeds` and `evader` mappings.
EvaderSettings LoadEvaderSettings(const YamlView& behaviour, std::uint64_t rng_seed);

}  // namespace pe::behaviour

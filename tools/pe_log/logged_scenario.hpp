#pragma once
// The scenario and map of a logged episode, from its PROVENANCE: the scenario text as logged
// (not the file as it is now), the map from the logged path (or an override), its hash checked.

#include <pe/provenance_t.hpp>

#include <memory>
#include <string>

#include "common/map_io.hpp"
#include "common/scenario.hpp"

namespace pe::logs {

struct LoggedScenario {
  Scenario scenario;  // path = the logged scenario path, seed = the logged seed
  MapData map;
  bool map_hash_matches = false;
  std::string map_hash_note;  // empty when it matches, else what differs
};

// Throws InputError naming the PROVENANCE field or the map file at fault. `map_override` (a map
// YAML) replaces the logged map path, e.g. when the log is read from another folder.
std::unique_ptr<LoggedScenario> LoadLoggedScenario(const pe::provenance_t& prov,
                                                   const std::string& map_override = "");

}  // namespace pe::logs

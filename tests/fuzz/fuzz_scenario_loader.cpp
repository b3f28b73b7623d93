// The scenario loader on fuzzed YAML, then the on-map check against the shipped arena. Bad
// input must end in an InputError, never a crash or another exception.

#include <string>

#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tests/fuzz/fuzz_entry.hpp"
#include "tests/fuzz/fuzz_scratch.hpp"

namespace pe::fuzz {

PE_FUZZ_TARGET(FuzzScenarioLoader) {
  static const MapData arena = LoadMap(PE_SOURCE_DIR "/maps/arena.yaml");
  // The seeds name their map as maps/<name>.yaml, beside the scratch file: the source tree's.
  static const bool maps_linked = LinkScratch("maps", PE_SOURCE_DIR "/maps");
  PE_FUZZ_CHECK(maps_linked);
  const std::string path = WriteScratch("scenario.yaml", reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = LoadScenario(path);
    PE_FUZZ_CHECK(s.tick_hz > 0.0 && s.time_limit_s > 0.0 && !s.robots.empty());
    CheckScenarioOnMap(s, arena.grid);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace pe::fuzz

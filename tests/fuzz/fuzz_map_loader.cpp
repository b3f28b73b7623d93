// The map loader on fuzzed input: a YAML file and the picture it names. Input layout: two bytes
// (little-endian) of YAML length, the YAML text, then the picture's bytes (written as pic.png;
// a YAML that names another file reads that file, which is fine). Bad input must end in an
// InputError, never a crash or another exception; a loaded map must be consistent.

#include <exception>
#include <string>

#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "tests/fuzz/fuzz_entry.hpp"
#include "tests/fuzz/fuzz_scratch.hpp"

namespace pe::fuzz {

PE_FUZZ_TARGET(FuzzMapLoader) {
  if (size < 2) return 0;
  const std::size_t yaml_len = std::min<std::size_t>(size - 2, data[0] | (data[1] << 8));
  const char* yaml = reinterpret_cast<const char*>(data + 2);
  WriteScratch("pic.png", yaml + yaml_len, size - 2 - yaml_len);
  const std::string path = WriteScratch("map.yaml", yaml, yaml_len);
  try {
    const MapData m = LoadMap(path);
    PE_FUZZ_CHECK(m.grid.width() > 0 && m.grid.height() > 0);
    PE_FUZZ_CHECK(m.picture_bgr.cols == m.grid.width() && m.picture_bgr.rows == m.grid.height());
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace pe::fuzz

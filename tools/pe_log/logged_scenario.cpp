#include "tools/pe_log/logged_scenario.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/input_error.hpp"

namespace pe::logs {
namespace {

// The logged scenario text in a temporary file of its own (LoadScenario reads files).
class TempScenarioFile {
 public:
  explicit TempScenarioFile(const std::string& text) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "pe_log_scenario_XXXXXX").string();
    const int fd = mkstemp(tmpl.data());
    if (fd < 0) throw std::runtime_error("cannot create a temporary file");
    close(fd);
    path_ = tmpl;
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempScenarioFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempScenarioFile(const TempScenarioFile&) = delete;
  TempScenarioFile& operator=(const TempScenarioFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

}  // namespace

std::unique_ptr<LoggedScenario> LoadLoggedScenario(const pe::provenance_t& prov,
                                                   const std::string& map_override) {
  if (prov.scenario_yaml.empty()) throw InputError("PROVENANCE.scenario_yaml is empty");
  auto out = std::make_unique<LoggedScenario>();
  {
    const TempScenarioFile file(prov.scenario_yaml);
    try {
      out->scenario = LoadScenario(file.path());
    } catch (const InputError& e) {
      // Name the logged scenario, not the temporary copy.
      throw InputError(
          Replace(e.what(), file.path(), "PROVENANCE.scenario_yaml (" + prov.scenario_path + ")"));
    }
  }
  out->scenario.path = prov.scenario_path;
  out->scenario.text = prov.scenario_yaml;
  out->scenario.seed = static_cast<std::uint64_t>(prov.seed);
  out->scenario.map_path = map_override.empty() ? prov.map_path : map_override;
  if (!std::filesystem::exists(out->scenario.map_path)) {
    throw InputError("PROVENANCE.map_path: map '" + out->scenario.map_path +
                     "' not found (run from the folder pe_run ran in, or pass --map)");
  }
  out->map = LoadMap(out->scenario.map_path);
  out->map_hash_matches = out->map.image_sha256 == prov.map_sha256;
  if (!out->map_hash_matches) {
    out->map_hash_note = "map picture " + out->map.image_path + " has SHA-256 " +
                         out->map.image_sha256 + ", the log says " + prov.map_sha256;
  }
  CheckScenarioOnMap(out->scenario, out->map.grid);
  return out;
}

}  // namespace pe::logs

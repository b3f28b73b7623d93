// pe_log summary FILE | pe_log check FILE [--map YAML]
// Reads an lcm-logger file of one episode (pe_run --log) with LCM's log-file API.
//  summary: one JSON line with the numbers the live run printed, plus the time per behaviour.
//  check:   re-simulates the episode from the logged motor commands with the simulator's own
//           code and compares the ground truth tick for tick: exit 0 "match: N ticks", exit 1
//           naming the first differing tick. Bad input (missing or corrupt log, flags): exit 2.

#include <CLI/CLI.hpp>
#include <iostream>

#include "common/input_error.hpp"
#include "tools/pe_log/check.hpp"
#include "tools/pe_log/logged_scenario.hpp"
#include "tools/pe_log/summary.hpp"

namespace {

int Summary(const std::string& path) {
  const pe::logs::EpisodeLog log = pe::logs::ReadEpisodeLog(path, false);
  const nlohmann::json j = pe::logs::Summarize(log);
  std::cout << j.dump() << std::endl;
  if (!j["complete"].get<bool>()) {
    std::cerr << "pe_log: " << path << ": no final EPISODE message (the log was cut short?)\n";
    return 1;
  }
  return 0;
}

int Check(const std::string& path, const std::string& map_override) {
  const pe::logs::EpisodeLog log = pe::logs::ReadEpisodeLog(path, false);
  const pe::provenance_t& prov = *log.provenance();
  if (prov.clock_mode != "lockstep") {
    throw pe::InputError(path + ": PROVENANCE.clock_mode is '" + prov.clock_mode +
                         "': only lockstep episodes can be re-simulated tick for tick");
  }
  const auto logged = pe::logs::LoadLoggedScenario(prov, map_override);
  if (!logged->map_hash_matches) throw pe::InputError(path + ": " + logged->map_hash_note);
  const pe::logs::CheckResult r = pe::logs::CheckEpisode(log, logged->scenario, logged->map.grid);
  if (!r.match) {
    std::cout << "mismatch at tick " << r.first_bad_tick << ": " << r.difference << " ("
              << r.ticks_compared << " ticks matched before)" << std::endl;
    return 1;
  }
  std::cout << "match: " << r.ticks_compared << " ticks";
  if (r.ticks_without_truth > 0) {
    std::cout << " (" << r.ticks_without_truth << " more re-simulated without a logged TRUTH)";
  }
  if (!r.note.empty()) std::cout << "; " << r.note;
  std::cout << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pe_log: read a pe_run log (lcm-logger file) offline"};
  app.require_subcommand(1);
  std::string summary_path, check_path, map_override;
  CLI::App* summary = app.add_subcommand("summary", "print the episode's outcome and figures");
  summary->add_option("file", summary_path, "lcm-logger log file")->required();
  CLI::App* check = app.add_subcommand("check", "re-simulate and compare the ground truth");
  check->add_option("file", check_path, "lcm-logger log file")->required();
  check->add_option("--map", map_override, "map YAML to use instead of the logged map path");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : pe::kExitBadInput;
  }
  try {
    if (*summary) return Summary(summary_path);
    return Check(check_path, map_override);
  } catch (const pe::InputError& e) {
    std::cerr << "pe_log: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_log: " << e.what() << "\n";
    return 1;
  }
}

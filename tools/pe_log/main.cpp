// pe_log summary FILE | pe_log check FILE [--map YAML] | pe_log record FILE [--lcm-url URL]
// Reads an lcm-logger file of one episode (pe_run --log) with LCM's log-file API.
//  summary: one JSON line with the numbers the live run printed, plus the time per behaviour.
//  check:   re-simulates the episode from the logged motor commands with the simulator's own
//           code and compares the ground truth tick for tick: exit 0 "match: N ticks", exit 1
//           "mismatch at tick K: ..." naming the first difference, or "gap at tick K: ..." when
//           the log lost a whole tick (cannot go on). Bad input (missing or corrupt log, flags):
//           exit 2.
//  record:  an lcm-logger that loses nothing: every channel into an LCM log file, with a deep
//           subscription queue (lcm-logger keeps LCM's default of 30 and drops messages of a fast
//           lockstep episode) and a 4 MB socket buffer; stops on SIGINT/SIGTERM.

#include <signal.h>
#include <lcm/lcm-cpp.hpp>
#include <optional>

#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/pe_log/check.hpp"
#include "tools/pe_log/logged_scenario.hpp"
#include "tools/pe_log/summary.hpp"
#include "tools/pe_log/telemetry_table.hpp"

namespace {

std::atomic<bool> g_stop{false};  // SIGINT/SIGTERM end a recording
void OnSignal(int) { g_stop = true; }

class Recorder {
 public:
  explicit Recorder(lcm::LogFile& file) : file_(file) {}
  void OnMessage(const lcm::ReceiveBuffer* buf, const std::string& channel) {
    lcm::LogEvent ev{};
    ev.timestamp = buf->recv_utime;
    ev.channel = channel;
    ev.datalen = static_cast<std::int32_t>(buf->data_size);
    ev.data = buf->data;
    if (file_.writeEvent(&ev) != 0) ++failed_;
    ++events_;
    if (channel == "TRUTH") ++truths_;
    if (channel == "EPISODE") ++episodes_;
  }
  std::int64_t events() const { return events_; }
  // An episode heard without its TRUTH: pe_sim was started without --monitor.
  bool truth_missing() const { return episodes_ > 0 && truths_ == 0; }
  std::int64_t failed() const { return failed_; }

 private:
  lcm::LogFile& file_;
  std::int64_t events_ = 0;
  std::int64_t failed_ = 0;
  std::int64_t truths_ = 0;
  std::int64_t episodes_ = 0;
};

int Record(const std::string& path, std::string url) {
  // A deep kernel buffer too, so that a descheduled recorder loses nothing (udpm only).
  if (url.rfind("udpm://", 0) == 0 && url.find("recv_buf_size") == std::string::npos) {
    url += (url.find('?') == std::string::npos ? "?" : "&") + std::string("recv_buf_size=4194304");
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) throw pe::InputError("--lcm-url '" + url + "': cannot open LCM");
  lcm::LogFile file(path, "w");
  if (!file.good()) throw pe::InputError(path + ": cannot write the log file");
  Recorder recorder(file);
  lcm.subscribe(".*", &Recorder::OnMessage, &recorder)->setQueueCapacity(1 << 20);
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);
  while (!g_stop) lcm.handleTimeout(50);
  while (lcm.handleTimeout(0) > 0) {
  }  // what is already queued
  std::cerr << "pe_log: recorded " << recorder.events() << " events to " << path << "\n";
  if (recorder.truth_missing()) {
    std::cerr << "pe_log: warning: EPISODE but no TRUTH recorded: start pe_sim and the agents "
                 "with --monitor (pe_run --log does)\n";
  }
  return recorder.failed() > 0 ? 1 : 0;
}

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
    std::cout << (r.gap ? "gap at tick " : "mismatch at tick ") << r.first_bad_tick << ": "
              << r.difference << " (" << r.ticks_compared << " ticks matched before)" << std::endl;
    return 1;
  }
  std::cout << "match: " << r.ticks_compared << " ticks";
  if (r.ticks_without_truth > 0) {
    std::cout << " (" << r.ticks_without_truth << " more re-simulated without a logged TRUTH)";
  }
  if (!r.rebuilt.empty()) {
    std::cout << "; " << r.rebuilt.size()
              << " command(s) lost by the logger rebuilt from the logged wheel speeds (";
    for (std::size_t i = 0; i < r.rebuilt.size() && i < 5; ++i) {
      std::cout << (i ? ", " : "") << r.rebuilt[i];
    }
    std::cout << (r.rebuilt.size() > 5 ? ", ...)" : ")");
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
  std::string telemetry_path, telemetry_robot;
  CLI::App* telemetry =
      app.add_subcommand("telemetry", "print one robot's telemetry beside its ground truth (CSV)");
  telemetry->add_option("file", telemetry_path, "lcm-logger log file")->required();
  telemetry->add_option("--robot", telemetry_robot, "robot id, e.g. P1")->required();
  std::string record_path, record_url;
  CLI::App* record = app.add_subcommand("record", "record every channel (until SIGINT/SIGTERM)");
  record->add_option("file", record_path, "log file to write")->required();
  record->add_option("--lcm-url", record_url, "LCM URL (default: LCM's own)");
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  try {
    if (*summary) return Summary(summary_path);
    if (*record) return Record(record_path, record_url);
    if (*telemetry) {
      pe::logs::WriteTelemetryTable(pe::logs::ReadEpisodeLog(telemetry_path, false),
                                    telemetry_robot, std::cout);
      return 0;
    }
    return Check(check_path, map_override);
  } catch (const pe::InputError& e) {
    std::cerr << "pe_log: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_log: " << e.what() << "\n";
    return 1;
  }
}

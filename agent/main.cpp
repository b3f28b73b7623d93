// pe_agent: the robot firmware. Receives SENSORS_<id>, answers MOTOR_<id>.
//   pe_agent --role pursuer|evader --id ID --config FILE [--policy parked|line|circle]
//            [--lcm-url URL] [--monitor] [--summary-out FILE] [--quiet]
//   pe_agent --config FILE --print-config   (every setting as it would run, as YAML; exit 0)
//   pe_agent --print-settings-table agent|planner   (the settings schema as docs/DESIGN.md's
//                                                    Markdown table, sections 13 and 11.7; exit 0)
// Without --policy the role's behaviour layer and the evolutionary planner drive the robot.
// Bad flags or a bad configuration: a message naming it, exit 2. SIGINT/SIGTERM: zero command,
// exit 0. --summary-out: at any exit after start-up (signal, watchdog, LCM failure) the run's
// summary (agent/summary.hpp) is written atomically.

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <optional>
#include <string>

#include "agent/config.hpp"
#include "agent/drivers/lcm_driver.hpp"
#include "agent/firmware.hpp"
#include "agent/parts.hpp"
#include "agent/policies/policy.hpp"
#include "agent/settings_schema.hpp"
#include "agent/summary.hpp"
#include "common/cli_checks.hpp"
#include "common/input_error.hpp"

namespace {

// Set by the signal handler; the one global the process needs.
volatile std::sig_atomic_t g_stop = 0;

void OnSignal(int) { g_stop = 1; }

void InstallSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pe::agent;
  CLI::App app{"pe_agent: pursuit-evasion robot firmware over LCM"};
  std::string role_name;
  std::string id;
  std::string config_file;
  std::string policy_name;
  std::string lcm_url;
  std::string summary_out;
  bool quiet = false;
  bool monitor = false;
  bool print_config = false;
  app.add_option("--role", role_name, "pursuer or evader (required unless --print-config)");
  app.add_option("--id", id, "robot id, the channel suffix (required unless --print-config)");
  app.add_option("--config", config_file, "agent configuration YAML (required)");
  app.add_option("--policy", policy_name,
                 "scripted policy replacing the behaviour: parked, line, circle");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default: LCM's own)");
  app.add_option("--summary-out", summary_out, "write the run's JSON summary here at exit");
  app.add_flag("--monitor", monitor,
               "publish TELEMETRY_<ID> and BELIEF_<ID>, for a viewer or logger");
  app.add_flag("--quiet", quiet, "no informational lines on stderr");
  int test_delay_ms = 0;
  app.add_option("--test-deliberate-delay-ms", test_delay_ms,
                 "test hook: each deliberation takes at least this long [ms]")
      ->check(CLI::Range(0, 10000));
  app.add_flag("--print-config", print_config,
               "print every setting of --config as it would run (defaults filled in), as YAML "
               "that loads back, and exit");
  std::string settings_table;
  app.add_option("--print-settings-table", settings_table,
                 "print the settings schema as a Markdown table and exit: agent (every setting, "
                 "docs/DESIGN.md section 13) or planner (the planner library's, section 11.7)")
      ->check(CLI::IsMember({"agent", "planner"}));
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;

  try {
    if (!settings_table.empty()) {
      std::cout << (settings_table == "agent" ? AgentSettingsTable() : PlannerSettingsTable());
      return 0;
    }
    if (print_config) {
      if (config_file.empty()) throw pe::InputError("--print-config needs --config FILE");
      const AgentConfig config = LoadAgentConfig(config_file);
      std::cout << AgentConfigToYaml(config);
      return 0;
    }
    if (role_name.empty()) throw pe::InputError("--role is required");
    if (id.empty()) throw pe::InputError("--id is required");
    if (config_file.empty()) throw pe::InputError("--config is required");
    const Role role = ParseRole(role_name, "--role");
    std::optional<Policy> policy;
    if (!policy_name.empty()) policy = ParsePolicy(policy_name, "--policy");
    const AgentConfig config = LoadAgentConfig(config_file);
    if (config.role != role) {
      throw pe::InputError("--role " + role_name + " does not match " + config_file +
                           ": robot.role " + RoleName(config.role));
    }
    if (config.robot_id != id) {
      throw pe::InputError("--id " + id + " does not match " + config_file + ": robot.id " +
                           config.robot_id);
    }
    InstallSignalHandlers();
    Firmware firmware(config, policy, policy ? FirmwareParts{} : MakeFirmwareParts(config));
    // A scripted policy draws no random numbers: its episode does not depend on the seed, so it
    // reports none and pe_sim does not check it.
    const std::optional<std::uint64_t> reported_seed =
        policy ? std::nullopt : std::optional<std::uint64_t>(config.seed);
    LcmDriver driver(firmware, {lcm_url, quiet, test_delay_ms, reported_seed, monitor});
    const int code = driver.Run([] { return g_stop != 0; });
    if (!summary_out.empty()) WriteSummary(firmware, summary_out);
    return code;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_agent: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_agent: error: " << e.what() << "\n";
    return 1;
  }
}

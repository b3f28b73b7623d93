#pragma once
// The agent's LCM driver: the only place in agent/ that knows LCM. Subscribes to nothing but
// SENSORS_<id>, converts frames to the HAL struct, hands them to the firmware, and publishes
// MOTOR_<id> and, with monitor on, TELEMETRY_<id> (agent_telemetry_t) and BELIEF_<id>
// (belief_map_t, deflated: common/belief_code.hpp). Holds the watchdog (monotonic clock: the
// hardware boundary).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "agent/firmware.hpp"
#include "agent/watchdog.hpp"

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace pe::agent {

struct DriverOptions {
  std::string lcm_url;  // empty: LCM's default
  bool quiet = false;   // no informational lines on stderr (errors still show)
  // Test hook: each deliberation takes at least this long (an agent slower than a tick).
  int test_deliberate_delay_ms = 0;
  // The seed every command reports (the seed handshake, lcmtypes/README.md): the configuration's,
  // or none for an agent that draws no random numbers (a scripted policy).
  std::optional<std::uint64_t> reported_seed;
  // Publish TELEMETRY_<id> and BELIEF_<id> (pe_agent --monitor). Off, the telemetry task still
  // runs (the summary file needs it) but nothing is encoded or sent: only tools read them.
  bool monitor = false;
};

class LcmDriver {
 public:
  // Throws InputError when LCM cannot be opened with the URL.
  LcmDriver(Firmware& firmware, DriverOptions options);
  ~LcmDriver();
  LcmDriver(const LcmDriver&) = delete;
  LcmDriver& operator=(const LcmDriver&) = delete;

  // Serves frames until should_stop() returns true or the watchdog gives up; publishes a zero
  // command before returning. Returns the process exit code (0 for a clean stop, 1 when LCM
  // fails).
  int Run(const std::function<bool()>& should_stop);

 private:
  // Decodes a frame: a new tick waits in pending_ (replacing, and counting, one not served yet);
  // anything else is served at once.
  void OnSensors(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  // Answers a frame (or counts it), then deliberates on it if it was a new tick.
  void Serve(const SensorFrame& frame);
  // Serves pending_ and then its copies (resends, answered from the cache).
  void ServePending();
  void ReportIgnored(const std::string& verdict, const std::string& why);
  void Publish(const MotorCommand& cmd);
  void PublishTelemetry();
  void PublishBelief();
  void Info(const std::string& line) const;

  Firmware& fw_;
  DriverOptions options_;
  std::unique_ptr<lcm::LCM> lcm_;
  Watchdog watchdog_;
  std::string motor_channel_;
  std::string telemetry_channel_;
  std::string belief_channel_;
  std::int64_t rejections_reported_ = 0;
  bool stop_reported_ = false;
  std::optional<SensorFrame> pending_;
  int pending_copies_ = 0;  // resends of pending_ that came while it waited
};

}  // namespace pe::agent

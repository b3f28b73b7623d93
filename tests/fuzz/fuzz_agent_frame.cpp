// The agent's frame path on fuzzed SENSORS payloads: decoded as OnSensors does (DecodeUntrusted)
// and converted by the LCM driver's own code (agent/drivers/lcm_driver.cpp is included for its
// internal ToFrame), then handed to the firmware after a valid first frame, as on the bus.
// Whatever comes in, nothing crashes and every answer is a finite command within [-1, 1].

#include <cmath>

#include "agent/drivers/lcm_driver.cpp"  // NOLINT: reaches the driver's internal ToFrame
#include "agent/parts.hpp"
#include "tests/fuzz/fuzz_entry.hpp"
#include "tests/fuzz/fuzz_frame.hpp"

namespace pe::fuzz {
namespace {

const agent::AgentConfig& Config() {
  static const agent::AgentConfig c =
      agent::LoadAgentConfig(PE_SOURCE_DIR "/tests/fuzz/agent_E1.yaml");
  return c;
}

void CheckAnswer(const agent::Firmware::Answer& a) {
  if (!a.command) return;
  PE_FUZZ_CHECK(std::isfinite(a.command->wheels.left) && std::abs(a.command->wheels.left) <= 1.0);
  PE_FUZZ_CHECK(std::isfinite(a.command->wheels.right) && std::abs(a.command->wheels.right) <= 1.0);
}

}  // namespace

PE_FUZZ_TARGET(FuzzAgentFrame) {
  pe::sensor_frame_t msg;
  if (DecodeUntrusted(msg, data, static_cast<int>(size)) < 0) return 0;  // counted as undecodable
  agent::SensorFrame frame;
  std::string why;
  if (!agent::ToFrame(msg, frame, why)) return 0;  // counted as rejected
  agent::Firmware fw(Config(), std::nullopt, agent::MakeFirmwareParts(Config()));
  agent::SensorFrame first;
  std::string first_why;
  PE_FUZZ_CHECK(agent::ToFrame(ValidFrame(0, kFuzzNonce), first, first_why));
  CheckAnswer(fw.Handle(first));
  CheckAnswer(fw.Handle(frame));
  return 0;
}

}  // namespace pe::fuzz

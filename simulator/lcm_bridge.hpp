#pragma once
// The only part of the simulator that includes LCM: publishes SENSORS_<id>, EPISODE, PROVENANCE
// and (with monitor on) TRUTH, receives MOTOR_<id> (decoded by hand so that undecodable payloads
// are counted).

#include <memory>
#include <string>
#include <vector>

#include "simulator/bus.hpp"

namespace lcm {
class LCM;
class ReceiveBuffer;
}  // namespace lcm

namespace pe::sim {

class LcmBridge : public Bus {
 public:
  // Throws std::runtime_error with a hint (multicast route) when LCM cannot start. `stop_fd`
  // (or -1) becomes readable when the process is asked to stop. Without `monitor` (pe_sim
  // --monitor) PublishTruth sends nothing: every process on the group receives every message,
  // and an episode without a viewer or logger has no reader of TRUTH.
  LcmBridge(const std::string& url, const std::vector<std::string>& robot_ids, int stop_fd,
            bool monitor);
  ~LcmBridge() override;

  void SetCommandHandler(CommandHandler handler) override { handler_ = std::move(handler); }
  void PublishFrame(int robot, const pe::sensor_frame_t& frame) override;
  void PublishTruth(const pe::world_state_t& msg) override;
  void PublishEpisode(const pe::episode_status_t& msg) override;
  void PublishProvenance(const pe::provenance_t& msg) override;
  bool Poll(std::chrono::microseconds timeout) override;

 private:
  // Carries the robot index of one MOTOR_<id> subscription.
  struct MotorSink {
    LcmBridge* bridge;
    int robot;
    void Handle(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  };
  void OnMotor(const lcm::ReceiveBuffer* rbuf, int robot);

  std::unique_ptr<lcm::LCM> lcm_;
  std::vector<std::string> robot_ids_;
  std::vector<std::string> sensor_channels_;
  std::vector<std::unique_ptr<MotorSink>> sinks_;
  int stop_fd_;
  bool monitor_;
  CommandHandler handler_;
  pe::motor_command_t scratch_;
};

}  // namespace pe::sim

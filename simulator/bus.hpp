#pragma once
// What the clocks need from the message bus. The LCM bridge implements it; nothing else here
// knows about LCM.

#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/provenance_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <chrono>
#include <functional>

namespace pe::sim {

class Bus {
 public:
  // Called for every MOTOR_<id> message: `robot` is the scenario index of the channel's robot;
  // `msg` is null when the payload could not be decoded.
  using CommandHandler = std::function<void(int robot, const pe::motor_command_t* msg)>;

  virtual ~Bus() = default;
  virtual void SetCommandHandler(CommandHandler handler) = 0;
  virtual void PublishFrame(int robot, const pe::sensor_frame_t& frame) = 0;
  virtual void PublishTruth(const pe::world_state_t& msg) = 0;
  virtual void PublishEpisode(const pe::episode_status_t& msg) = 0;
  virtual void PublishProvenance(const pe::provenance_t& msg) = 0;
  // Waits at most `timeout` for traffic and delivers what arrived. Returns false when a stop
  // (SIGINT/SIGTERM) was requested.
  virtual bool Poll(std::chrono::microseconds timeout) = 0;
};

}  // namespace pe::sim

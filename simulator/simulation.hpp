#pragma once
// One episode's simulation, independent of any clock or bus: senses (fills sensor frames), steps
// the physics one tick with the commands given, judges the episode, and fills TRUTH and EPISODE
// messages. Deterministic: the same scenario and commands give the same states bit for bit.

#include <pe/episode_status_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <cstdint>
#include <vector>

#include "simulator/episode.hpp"
#include "simulator/episode_digest.hpp"
#include "simulator/vision.hpp"
#include "simulator/world.hpp"

namespace pe::sim {

// Counters kept by the clock and the bus, reported in EPISODE and the final JSON line.
struct LinkCounters {
  std::int64_t frames_sent = 0;
  std::int64_t frames_resent = 0;
  std::int64_t commands_received = 0;
  std::int64_t commands_rejected = 0;
  std::int64_t commands_clamped = 0;
};

class Simulation {
 public:
  Simulation(const Scenario& scenario, const OccupancyGrid& grid, std::int64_t nonce);

  std::int64_t tick() const { return tick_; }  // the next tick to apply
  std::int64_t utime() const { return UtimeOf(tick_); }
  std::int64_t UtimeOf(std::int64_t tick) const;  // [us]
  double elapsed_s() const { return static_cast<double>(tick_) / scenario_.tick_hz; }
  std::int64_t nonce() const { return nonce_; }
  const World& world() const { return world_; }
  const EpisodeState& state() const { return state_; }
  const EpisodeRules& rules() const { return rules_; }

  // Fills the frame of robot `robot` for the current tick (allocation-free once sized).
  void FillFrame(int robot, pe::sensor_frame_t& frame);
  // Applies one command per robot for the current tick: substeps, capture and goal checks, the
  // time limit. Does nothing once the episode is over.
  void Step(const std::vector<WheelCommand>& commands);
  // Ends the episode as aborted with a reason (first reason wins).
  void Abort(const std::string& reason);

  // TRUTH after the last step (tick = the tick whose commands were applied).
  // Hashes of every frame filled, command applied and state stepped to so far.
  const EpisodeDigest& digest() const { return digest_; }
  void FillTruth(pe::world_state_t& msg) const;
  void FillStatus(const LinkCounters& counters, pe::episode_status_t& msg) const;

 private:
  const Scenario& scenario_;
  const std::int64_t nonce_;
  World world_;
  EpisodeRules rules_;
  VisionScanner scanner_;
  EpisodeState state_;
  EpisodeDigest digest_;
  pe::world_state_t digest_truth_;  // the state after the last step, for digest_
  std::int64_t tick_ = 0;
  // Scratch reused every tick.
  std::vector<Vec2> centres_;
  std::vector<double> radii_;
  std::vector<RayHit> hits_;
  std::vector<int> hit_robot_slot_;
};

}  // namespace pe::sim

#pragma once
// pe_sim --truth-out FILE: the ground-truth paths as CSV, for tools that do not read LCM logs
// (pe_experiment). One row at t = 0 (the starts) and one per TRUTH message:
//   tick,t_s,<ID>_x_m,<ID>_y_m,<ID>_theta_rad,<ID>_blocked,... (robots in scenario order;
//   blocked: 1 when the tick's last substep was refused)
// Implemented as a bus decorator so that the clocks need not know about it.

#include <fstream>
#include <string>

#include "common/scenario.hpp"
#include "simulator/bus.hpp"

namespace pe::sim {

class TruthCsvBus : public Bus {
 public:
  // Throws InputError naming --truth-out when the file cannot be written.
  TruthCsvBus(Bus& inner, const Scenario& scenario, const std::string& path);

  void SetCommandHandler(CommandHandler h) override { inner_.SetCommandHandler(std::move(h)); }
  void PublishFrame(int robot, const pe::sensor_frame_t& f) override {
    inner_.PublishFrame(robot, f);
  }
  void PublishTruth(const pe::world_state_t& msg) override;
  void PublishEpisode(const pe::episode_status_t& msg) override { inner_.PublishEpisode(msg); }
  void PublishProvenance(const pe::provenance_t& msg) override { inner_.PublishProvenance(msg); }
  bool Poll(std::chrono::microseconds timeout) override { return inner_.Poll(timeout); }

 private:
  Bus& inner_;
  std::ofstream out_;
};

}  // namespace pe::sim

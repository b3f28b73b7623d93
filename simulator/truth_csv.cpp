#include "simulator/truth_csv.hpp"

#include <iomanip>

#include "common/input_error.hpp"

namespace pe::sim {

TruthCsvBus::TruthCsvBus(Bus& inner, const Scenario& scenario, const std::string& path)
    : inner_(inner), out_(path) {
  if (!out_) throw InputError("--truth-out: cannot write '" + path + "'");
  out_.precision(17);
  out_ << "tick,t_s";
  for (const RobotSpec& r : scenario.robots) {
    out_ << "," << r.id << "_x_m," << r.id << "_y_m," << r.id << "_theta_rad," << r.id
         << "_blocked";
  }
  out_ << "\n-1,0";
  for (const RobotSpec& r : scenario.robots) {
    out_ << "," << r.start.x << "," << r.start.y << "," << r.start.theta << ",0";
  }
  out_ << "\n";
}

void TruthCsvBus::PublishTruth(const pe::world_state_t& msg) {
  inner_.PublishTruth(msg);
  out_ << msg.tick << "," << std::setprecision(12) << static_cast<double>(msg.utime) / 1e6
       << std::setprecision(17);
  for (const pe::robot_state_t& r : msg.robots) {
    out_ << "," << r.x << "," << r.y << "," << r.theta << "," << (r.blocked ? 1 : 0);
  }
  out_ << "\n";
}

}  // namespace pe::sim

#include "agent/tasks/sensing_task.hpp"

#include <cmath>

namespace pe::agent {

double Inradius(const TriangleShape& s) {
  const double side = std::hypot(s.length_m, s.base_m / 2.0);
  const double area = s.length_m * s.base_m / 2.0;
  return area / ((s.base_m + 2.0 * side) / 2.0);
}

std::vector<Sighting> ExtractSightings(const SensorFrame& frame, double push_m) {
  const std::size_t n_ids = frame.robot_ids.size();
  std::vector<Vec2> sum(n_ids, Vec2::Zero());
  std::vector<int> count(n_ids, 0);
  std::vector<RobotClass> cls(n_ids, RobotClass::kNone);
  const Vec2 origin = frame.pose.position();
  for (const VisionRay& r : frame.rays) {
    if (r.hit != RayHit::kRobot || r.robot_index < 0 ||
        static_cast<std::size_t>(r.robot_index) >= n_ids) {
      continue;
    }
    const double a = frame.pose.theta + r.angle_rad;
    sum[r.robot_index] += origin + (r.distance_m + push_m) * Vec2(std::cos(a), std::sin(a));
    ++count[r.robot_index];
    cls[r.robot_index] = r.robot_class;
  }
  std::vector<Sighting> out;
  for (std::size_t i = 0; i < n_ids; ++i) {
    if (count[i] == 0 || frame.robot_ids[i] == frame.robot_id) continue;
    Sighting s;
    s.t_s = frame.now_s();
    s.position = sum[i] / count[i];
    s.robot_id = frame.robot_ids[i];
    s.robot_class = cls[i];
    s.rays = count[i];
    out.push_back(s);
  }
  return out;
}

SensingTask::SensingTask(const TriangleShape& other_footprint, std::size_t max_history)
    : push_m_(Inradius(other_footprint)), max_history_(max_history) {}

void SensingTask::Run(AgentState& state) {
  const std::vector<Sighting> seen = ExtractSightings(state.frame, push_m_);
  state.sees_other = !seen.empty();
  if (state.sees_other && state.first_sighting_s < 0.0) state.first_sighting_s = state.now_s;
  state.sightings.insert(state.sightings.end(), seen.begin(), seen.end());
  if (state.sightings.size() > max_history_) {
    state.sightings.erase(state.sightings.begin(),
                          state.sightings.begin() + (state.sightings.size() - max_history_));
  }
}

}  // namespace pe::agent

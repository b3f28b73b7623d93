#include "simulator/episode_digest.hpp"

#include <cstdio>

namespace pe::sim {

void Fnv1a64::Add(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h_ ^= p[i];
    h_ *= 0x100000001b3ULL;
  }
}

void Fnv1a64::AddString(const std::string& s) {
  AddValue(s.size());
  Add(s.data(), s.size());
}

void EpisodeDigest::AddFrame(const pe::sensor_frame_t& f) {
  Fnv1a64& h = sensors_;
  h.AddValue(f.utime);
  h.AddValue(f.tick);
  h.AddString(f.robot_id);
  h.AddValue(f.x);
  h.AddValue(f.y);
  h.AddValue(f.theta);
  for (int i = 0; i < 3; ++i) {
    h.AddValue(f.range_angle[i]);
    h.AddValue(f.range_distance[i]);
    h.AddValue(f.range_max[i]);
  }
  h.AddValue(f.num_rays);
  for (int i = 0; i < f.num_rays; ++i) {
    const auto k = static_cast<std::size_t>(i);
    h.AddValue(f.ray_angle[k]);
    h.AddValue(f.ray_distance[k]);
    h.AddValue(f.ray_hit[k]);
    h.AddValue(f.ray_class[k]);
    h.AddValue(f.ray_robot[k]);
  }
  h.AddValue(f.num_robot_ids);
  for (const std::string& id : f.robot_ids) h.AddString(id);
  h.AddValue(f.vision_range);
}

void EpisodeDigest::AddCommands(std::int64_t tick, const std::vector<WheelCommand>& commands) {
  motor_.AddValue(tick);
  for (const WheelCommand& c : commands) {
    motor_.AddValue(c.left);
    motor_.AddValue(c.right);
  }
}

void EpisodeDigest::AddTruth(const pe::world_state_t& t) {
  Fnv1a64& h = truth_;
  h.AddValue(t.utime);
  h.AddValue(t.tick);
  h.AddValue(t.num_robots);
  for (const pe::robot_state_t& r : t.robots) {
    h.AddString(r.robot_id);
    h.AddString(r.role);
    h.AddValue(r.x);
    h.AddValue(r.y);
    h.AddValue(r.theta);
    h.AddValue(r.left_mps);
    h.AddValue(r.right_mps);
    h.AddValue(r.blocked);
    h.AddValue(r.distance_travelled_m);
  }
}

std::string DigestHex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace pe::sim

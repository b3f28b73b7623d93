#pragma once
// Hashes of an episode as the simulator saw it: every sensor frame it filled, every command it
// applied and every state after a step, each over the decoded values (FNV-1a, 64 bit), so that a
// change made for speed can be shown to leave episodes exactly as they were (the speed issue's
// determinism guard; tests/integration/data/digests.txt). The nonce is left out: it is drawn per
// episode. Resent frames are the same frame and are hashed once.

#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "simulator/kinematics.hpp"

namespace pe::sim {

class Fnv1a64 {
 public:
  void Add(const void* data, std::size_t size);
  template <class T>
  void AddValue(const T& v) {
    Add(&v, sizeof(v));
  }
  void AddString(const std::string& s);
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

class EpisodeDigest {
 public:
  void AddFrame(const pe::sensor_frame_t& f);
  void AddCommands(std::int64_t tick, const std::vector<WheelCommand>& commands);
  void AddTruth(const pe::world_state_t& t);

  std::uint64_t sensors() const { return sensors_.value(); }
  std::uint64_t motor() const { return motor_.value(); }
  std::uint64_t truth() const { return truth_.value(); }

 private:
  Fnv1a64 sensors_, motor_, truth_;
};

// 16 lower-case hex digits.
std::string DigestHex(std::uint64_t v);

}  // namespace pe::sim

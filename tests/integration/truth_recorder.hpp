#pragma once
// Test helper: records the TRUTH and EPISODE channels of one LCM URL in a background thread, the
// way a tool would, so that integration tests can compare whole ground-truth streams.

#include <lcm/lcm-cpp.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/world_state_t.hpp>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace pe::test {

// One tick of ground truth without the nonce (which differs from run to run by design).
struct TruthTick {
  std::int64_t tick = 0;
  std::int64_t utime = 0;
  std::vector<std::array<double, 3>> poses;  // x, y, theta per robot, exact
  std::vector<double> travelled_m;
  bool operator==(const TruthTick& o) const {
    return tick == o.tick && utime == o.utime && poses == o.poses;
  }
};

class TruthRecorder {
 public:
  explicit TruthRecorder(const std::string& url) : lcm_(url) {
    if (!lcm_.good()) return;
    lcm_.subscribe("TRUTH", &TruthRecorder::OnTruth, this)->setQueueCapacity(100000);
    lcm_.subscribe("EPISODE", &TruthRecorder::OnEpisode, this)->setQueueCapacity(1000);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(20);
    });
  }
  ~TruthRecorder() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool good() { return lcm_.good(); }

  std::vector<TruthTick> Ticks() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ticks_;
  }
  std::int64_t LastTick() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ticks_.empty() ? -1 : ticks_.back().tick;
  }
  std::vector<episode_status_t> Episodes() {
    std::lock_guard<std::mutex> lock(mutex_);
    return episodes_;
  }

 private:
  void OnTruth(const lcm::ReceiveBuffer*, const std::string&, const world_state_t* msg) {
    TruthTick t;
    t.tick = msg->tick;
    t.utime = msg->utime;
    for (const auto& r : msg->robots) {
      t.poses.push_back({r.x, r.y, r.theta});
      t.travelled_m.push_back(r.distance_travelled_m);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // Duplicates (a resent tick's truth is never sent twice, but be safe) keep the first copy.
    if (!ticks_.empty() && ticks_.back().tick >= t.tick) return;
    ticks_.push_back(std::move(t));
  }
  void OnEpisode(const lcm::ReceiveBuffer*, const std::string&, const episode_status_t* msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    episodes_.push_back(*msg);
  }

  lcm::LCM lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mutex_;
  std::vector<TruthTick> ticks_;
  std::vector<episode_status_t> episodes_;
};

}  // namespace pe::test

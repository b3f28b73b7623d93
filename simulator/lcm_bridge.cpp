#include "simulator/lcm_bridge.hpp"

#include <sys/select.h>

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <stdexcept>

#include "common/lcm_decode.hpp"

namespace pe::sim {
namespace {
// LCM's default queue of 30 drops silently when full (docs/DESIGN.md section 8).
constexpr int kQueueCapacity = 1000;
}  // namespace

LcmBridge::LcmBridge(const std::string& url, const std::vector<std::string>& robot_ids, int stop_fd,
                     bool monitor)
    : lcm_(std::make_unique<lcm::LCM>(url)),
      robot_ids_(robot_ids),
      stop_fd_(stop_fd),
      monitor_(monitor) {
  if (!lcm_->good()) {
    throw std::runtime_error(
        "cannot start LCM on '" + (url.empty() ? std::string("(default)") : url) +
        "'. LCM needs a multicast route; on a machine without one run (as root): "
        "ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo");
  }
  for (std::size_t i = 0; i < robot_ids.size(); ++i) {
    sensor_channels_.push_back("SENSORS_" + robot_ids[i]);
    sinks_.push_back(std::make_unique<MotorSink>(MotorSink{this, static_cast<int>(i)}));
    // A plain function with a context (not a member-function subscription): UBSan's vptr check
    // trips over LCM 1.3.1's member-handler subscription class.
    lcm::Subscription* sub = lcm_->subscribeFunction(
        "MOTOR_" + robot_ids[i],
        +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, MotorSink* sink) {
          sink->Handle(rbuf, channel);
        },
        sinks_.back().get());
    sub->setQueueCapacity(kQueueCapacity);
  }
}

LcmBridge::~LcmBridge() = default;

void LcmBridge::MotorSink::Handle(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  bridge->OnMotor(rbuf, robot);
}

void LcmBridge::OnMotor(const lcm::ReceiveBuffer* rbuf, int robot) {
  if (!handler_) return;
  // Undecodable (truncated, another type fingerprint) or addressed to another robot: rejected.
  if (DecodeUntrusted(scratch_, rbuf->data, static_cast<int>(rbuf->data_size)) < 0 ||
      scratch_.robot_id != robot_ids_[static_cast<std::size_t>(robot)]) {
    handler_(robot, nullptr);
    return;
  }
  handler_(robot, &scratch_);
}

void LcmBridge::PublishFrame(int robot, const pe::sensor_frame_t& frame) {
  lcm_->publish(sensor_channels_[static_cast<std::size_t>(robot)], &frame);
}
void LcmBridge::PublishTruth(const pe::world_state_t& msg) {
  if (monitor_) lcm_->publish("TRUTH", &msg);
}
void LcmBridge::PublishEpisode(const pe::episode_status_t& msg) { lcm_->publish("EPISODE", &msg); }
void LcmBridge::PublishProvenance(const pe::provenance_t& msg) {
  lcm_->publish("PROVENANCE", &msg);
}

bool LcmBridge::Poll(std::chrono::microseconds timeout) {
  const int fd = lcm_->getFileno();
  fd_set fds;
  FD_ZERO(&fds);
  FD_SET(fd, &fds);
  int max_fd = fd;
  if (stop_fd_ >= 0) {
    FD_SET(stop_fd_, &fds);
    max_fd = std::max(max_fd, stop_fd_);
  }
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout.count() / 1000000);
  tv.tv_usec = static_cast<suseconds_t>(timeout.count() % 1000000);
  const int n = select(max_fd + 1, &fds, nullptr, nullptr, &tv);
  if (n > 0 && stop_fd_ >= 0 && FD_ISSET(stop_fd_, &fds)) return false;
  if (n <= 0 || !FD_ISSET(fd, &fds)) return true;
  lcm_->handle();
  // Drain what else is already queued without waiting again.
  for (int i = 0; i < 64; ++i) {
    FD_ZERO(&fds);
    FD_SET(fd, &fds);
    timeval zero{};
    if (select(fd + 1, &fds, nullptr, nullptr, &zero) <= 0) break;
    lcm_->handle();
  }
  return true;
}

}  // namespace pe::sim

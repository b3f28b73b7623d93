#pragma once
// One episode's messages, decoded, from an lcm-logger file (offline) or from live LCM traffic.
// Messages of another episode (another nonce) are counted and dropped; per docs/DESIGN.md section
// 8, time goes by the utime inside each message, never by the logger's wall-clock stamps.

#include <pe/agent_telemetry_t.hpp>
#include <pe/belief_map_t.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/provenance_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pe::logs {

// What a channel name means: TRUTH, EPISODE, PROVENANCE, or <KIND>_<ROBOT ID>.
enum class ChannelKind {
  kTruth,
  kEpisode,
  kProvenance,
  kMotor,
  kSensors,
  kTelemetry,
  kBelief,
  kOther
};
struct ChannelName {
  ChannelKind kind = ChannelKind::kOther;
  std::string robot_id;  // for the per-robot channels
};
ChannelName ParseChannel(const std::string& channel);

struct LogCounts {
  std::int64_t events = 0;          // every event seen
  std::int64_t used = 0;            // decoded and kept
  std::int64_t undecodable = 0;     // a project channel whose payload did not decode
  std::int64_t foreign = 0;         // another episode's nonce
  std::int64_t other_channels = 0;  // channels that are not the project's
  std::int64_t skipped = 0;         // read past without decoding (sensor frames, when not wanted)
};

class EpisodeLog {
 public:
  // Keeps only messages with this nonce from now on. Without a lock, the first message that
  // carries a nonce sets it.
  void LockNonce(std::int64_t nonce) { nonce_ = nonce; }
  std::optional<std::int64_t> nonce() const { return nonce_; }

  // Decodes and keeps one event. A PROVENANCE with another nonce is counted as foreign, unless
  // `follow_new_episode` (a live viewer): then everything so far is dropped and the new episode
  // is followed.
  void Add(const std::string& channel, const void* data, int len, bool follow_new_episode = false);
  // An event read past without decoding: counted, not kept.
  void Skip() {
    ++counts_.events;
    ++counts_.skipped;
  }
  // Orders every per-channel list by utime (stable): a log holds them in arrival order.
  void SortByTime();

  const std::optional<pe::provenance_t>& provenance() const { return provenance_; }
  const std::vector<pe::world_state_t>& truth() const { return truth_; }
  const std::vector<pe::episode_status_t>& episodes() const { return episodes_; }
  const std::map<std::string, std::vector<pe::motor_command_t>>& motors() const { return motors_; }
  const std::map<std::string, std::vector<pe::sensor_frame_t>>& sensors() const { return sensors_; }
  const std::map<std::string, std::vector<pe::agent_telemetry_t>>& telemetry() const {
    return telemetry_;
  }
  const std::map<std::string, std::vector<pe::belief_map_t>>& beliefs() const { return beliefs_; }
  const LogCounts& counts() const { return counts_; }

  // The final EPISODE (the first one that is not "running"), or null when the log has none.
  const pe::episode_status_t* FinalEpisode() const;
  // Simulated time of the last message kept [us] (0 when empty).
  std::int64_t LastUtime() const;

 private:
  bool Keep(std::int64_t nonce);
  void Clear();

  std::optional<std::int64_t> nonce_;
  std::optional<pe::provenance_t> provenance_;
  std::vector<pe::world_state_t> truth_;
  std::vector<pe::episode_status_t> episodes_;
  std::map<std::string, std::vector<pe::motor_command_t>> motors_;
  std::map<std::string, std::vector<pe::sensor_frame_t>> sensors_;
  std::map<std::string, std::vector<pe::agent_telemetry_t>> telemetry_;
  std::map<std::string, std::vector<pe::belief_map_t>> beliefs_;
  LogCounts counts_;
};

// For an event of a project channel whose type fingerprint (its first 8 bytes) is not the one
// of this build's message: what the channel holds and what these tools read. Otherwise nullopt.
std::optional<std::string> OtherVersion(const std::string& channel, const void* data, int len);

// Reads an lcm-logger file with LCM's log-file API. The episode is the one of the first
// decodable PROVENANCE message. Throws InputError naming the file when it cannot be opened, holds
// no events (not an LCM log), holds a message of another version of the messages (OtherVersion;
// naming the recording commit from PROVENANCE when that decodes) or has no PROVENANCE (not a
// pe_sim episode). `with_sensors` false skips the (large) sensor frames.
EpisodeLog ReadEpisodeLog(const std::string& path, bool with_sensors = true);

// The last element whose utime <= t_us in a list sorted by utime, or null.
template <typename Msg>
const Msg* LastAtOrBefore(const std::vector<Msg>& list, std::int64_t t_us) {
  const Msg* found = nullptr;
  std::size_t lo = 0, hi = list.size();
  while (lo < hi) {  // first element with utime > t_us
    const std::size_t mid = (lo + hi) / 2;
    if (list[mid].utime <= t_us) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  if (lo > 0) found = &list[lo - 1];
  return found;
}

}  // namespace pe::logs

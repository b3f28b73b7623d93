#include "tools/pe_log/episode_log.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "common/input_error.hpp"
#include "common/lcm_decode.hpp"

namespace pe::logs {
namespace {

template <typename Msg>
std::optional<Msg> Decode(const void* data, int len) {
  Msg msg;
  if (data == nullptr || len <= 0 || DecodeUntrusted(msg, data, len) != len) return std::nullopt;
  return msg;
}

template <typename Msg>
void SortList(std::vector<Msg>& list) {
  std::stable_sort(list.begin(), list.end(),
                   [](const Msg& a, const Msg& b) { return a.utime < b.utime; });
}

template <typename Map>
void SortMap(Map& m) {
  for (auto& [id, list] : m) SortList(list);
}

template <typename Map>
std::int64_t LastOfMap(const Map& m) {
  std::int64_t t = 0;
  for (const auto& [id, list] : m) {
    if (!list.empty()) t = std::max(t, list.back().utime);
  }
  return t;
}

std::string Hex(std::uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << std::setw(16) << std::setfill('0') << v;
  return s.str();
}

// The message type a project channel carries in this build: its name and lcm-gen fingerprint.
template <typename Msg>
std::pair<std::string, std::uint64_t> TypeOf() {
  return {std::string("pe.") + Msg::getTypeName(), static_cast<std::uint64_t>(Msg::getHash())};
}

std::optional<std::pair<std::string, std::uint64_t>> ChannelType(ChannelKind kind) {
  switch (kind) {
    case ChannelKind::kTruth:
      return TypeOf<pe::world_state_t>();
    case ChannelKind::kEpisode:
      return TypeOf<pe::episode_status_t>();
    case ChannelKind::kProvenance:
      return TypeOf<pe::provenance_t>();
    case ChannelKind::kMotor:
      return TypeOf<pe::motor_command_t>();
    case ChannelKind::kSensors:
      return TypeOf<pe::sensor_frame_t>();
    case ChannelKind::kTelemetry:
      return TypeOf<pe::agent_telemetry_t>();
    case ChannelKind::kBelief:
      return TypeOf<pe::belief_map_t>();
    case ChannelKind::kOther:
      break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> OtherVersion(const std::string& channel, const void* data, int len) {
  const auto type = ChannelType(ParseChannel(channel).kind);
  // Shorter than a fingerprint: a corrupt event, which decoding counts, not a version.
  if (!type || data == nullptr || len < 8) return std::nullopt;
  std::uint8_t b[8];
  std::memcpy(b, data, 8);
  std::uint64_t found = 0;
  for (const std::uint8_t byte : b) found = (found << 8) | byte;  // LCM writes it big-endian
  if (found == type->second) return std::nullopt;
  return "channel " + channel + " holds a " + type->first + " of fingerprint " + Hex(found) +
         ", and these tools read " + type->first + " of fingerprint " + Hex(type->second);
}

ChannelName ParseChannel(const std::string& channel) {
  if (channel == "TRUTH") return {ChannelKind::kTruth, ""};
  if (channel == "EPISODE") return {ChannelKind::kEpisode, ""};
  if (channel == "PROVENANCE") return {ChannelKind::kProvenance, ""};
  static constexpr std::pair<const char*, ChannelKind> kPrefixes[] = {
      {"MOTOR_", ChannelKind::kMotor},
      {"SENSORS_", ChannelKind::kSensors},
      {"TELEMETRY_", ChannelKind::kTelemetry},
      {"BELIEF_", ChannelKind::kBelief}};
  for (const auto& [prefix, kind] : kPrefixes) {
    const std::string p(prefix);
    if (channel.size() > p.size() && channel.compare(0, p.size(), p) == 0) {
      return {kind, channel.substr(p.size())};
    }
  }
  return {};
}

bool EpisodeLog::Keep(std::int64_t nonce) {
  if (!nonce_) nonce_ = nonce;
  if (nonce != *nonce_) {
    ++counts_.foreign;
    return false;
  }
  ++counts_.used;
  return true;
}

void EpisodeLog::Clear() {
  const LogCounts counts = counts_;
  *this = EpisodeLog();
  counts_ = counts;
}

void EpisodeLog::Add(const std::string& channel, const void* data, int len,
                     bool follow_new_episode) {
  ++counts_.events;
  const ChannelName name = ParseChannel(channel);
  // Decodes into `list` when the payload is valid and of this episode.
  const auto add = [&](auto& list) {
    using Msg = typename std::decay_t<decltype(list)>::value_type;
    std::optional<Msg> msg = Decode<Msg>(data, len);
    if (!msg) {
      ++counts_.undecodable;
      return;
    }
    if (Keep(msg->nonce)) list.push_back(std::move(*msg));
  };
  switch (name.kind) {
    case ChannelKind::kTruth:
      add(truth_);
      break;
    case ChannelKind::kEpisode:
      add(episodes_);
      break;
    case ChannelKind::kProvenance: {
      std::optional<pe::provenance_t> msg = Decode<pe::provenance_t>(data, len);
      if (!msg) {
        ++counts_.undecodable;
        break;
      }
      if (follow_new_episode && nonce_ && msg->nonce != *nonce_) {
        Clear();
        nonce_ = msg->nonce;
      }
      if (Keep(msg->nonce) && !provenance_) provenance_ = std::move(*msg);
      break;
    }
    case ChannelKind::kMotor:
      add(motors_[name.robot_id]);
      break;
    case ChannelKind::kSensors:
      add(sensors_[name.robot_id]);
      break;
    case ChannelKind::kTelemetry:
      add(telemetry_[name.robot_id]);
      break;
    case ChannelKind::kBelief:
      add(beliefs_[name.robot_id]);
      break;
    case ChannelKind::kOther:
      ++counts_.other_channels;
      break;
  }
}

void EpisodeLog::SortByTime() {
  SortList(truth_);
  SortList(episodes_);
  SortMap(motors_);
  SortMap(sensors_);
  SortMap(telemetry_);
  SortMap(beliefs_);
}

const pe::episode_status_t* EpisodeLog::FinalEpisode() const {
  for (const pe::episode_status_t& e : episodes_) {
    if (e.state != pe::episode_status_t::RUNNING) return &e;
  }
  return nullptr;
}

std::int64_t EpisodeLog::LastUtime() const {
  std::int64_t t = 0;
  if (!truth_.empty()) t = std::max(t, truth_.back().utime);
  if (!episodes_.empty()) t = std::max(t, episodes_.back().utime);
  t = std::max(
      {t, LastOfMap(motors_), LastOfMap(sensors_), LastOfMap(telemetry_), LastOfMap(beliefs_)});
  return t;
}

EpisodeLog ReadEpisodeLog(const std::string& path, bool with_sensors) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": no such log file");
  }
  // Two passes: the episode is the one of the first PROVENANCE, which need not come first.
  std::optional<std::int64_t> nonce;
  std::string commit;
  std::optional<std::string> other_version;  // the first event of a type these tools do not know
  std::int64_t events = 0;
  {
    lcm::LogFile file(path, "r");
    if (!file.good()) throw InputError(path + ": cannot open the log file");
    while (const lcm::LogEvent* ev = file.readNextEvent()) {
      ++events;
      if (!other_version) other_version = OtherVersion(ev->channel, ev->data, ev->datalen);
      if (!nonce && ev->channel == "PROVENANCE") {
        if (auto p = Decode<pe::provenance_t>(ev->data, ev->datalen)) {
          nonce = p->nonce;
          commit = p->git_commit;
        }
      }
    }
  }
  if (events == 0) throw InputError(path + ": not an LCM log file (no events could be read)");
  // Read with other definitions, such messages would be dropped as undecodable and the episode
  // would look incomplete; the tools of the recording commit read it whole.
  if (other_version) {
    const std::string by =
        nonce ? "at commit " + (commit.empty() ? std::string("(unknown)") : commit) +
                    " (its PROVENANCE); read it with the tools built from that commit"
              : "at an unknown commit (its PROVENANCE does not decode with these messages)";
    throw InputError(path + ": recorded by another version of the messages: " + *other_version +
                     " (lcmtypes/README.md, \"Version history\"). It was recorded " + by);
  }
  if (!nonce) {
    throw InputError(path + ": no PROVENANCE message in " + std::to_string(events) +
                     " events (not a log of a pe_sim episode?)");
  }
  EpisodeLog log;
  log.LockNonce(*nonce);
  lcm::LogFile file(path, "r");
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    if (!with_sensors && ev->channel.rfind("SENSORS_", 0) == 0) {
      log.Skip();
      continue;
    }
    log.Add(ev->channel, ev->data, ev->datalen);
  }
  log.SortByTime();
  return log;
}

}  // namespace pe::logs

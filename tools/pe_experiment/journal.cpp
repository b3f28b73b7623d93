#include "tools/pe_experiment/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/input_error.hpp"

namespace pe::experiment {
namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double Num(const json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

json PathJson(const std::vector<TimedPoint>& path) {
  json a = json::array();
  for (const TimedPoint& p : path) a.push_back({Num(p.t_s), Num(p.p.x()), Num(p.p.y())});
  return a;
}
std::vector<TimedPoint> PathFrom(const json& a) {
  std::vector<TimedPoint> path;
  for (const json& p : a) path.push_back({Num(p.at(0)), Vec2(Num(p.at(1)), Num(p.at(2)))});
  return path;
}

std::string Bits(const std::vector<bool>& v) {
  std::string s;
  for (const bool b : v) s += b ? '1' : '0';
  return s;
}
std::vector<bool> BitsFrom(const std::string& s) {
  std::vector<bool> v;
  for (const char c : s) v.push_back(c == '1');
  return v;
}

json AccountJson(const AgentAccount& a) {
  json modes = json::object();
  for (const auto& [m, s] : a.mode_time_s) modes[m] = Num(s);
  json predictions = json::array();
  for (const auto& p : a.predictions) {
    predictions.push_back({Num(p.t_s), Num(p.target_t_s), Num(p.p.x()), Num(p.p.y())});
  }
  json holds = json::array();
  for (const auto& [from, to] : a.holds_s) holds.push_back({Num(from), Num(to)});
  return {{"mode_time_s", modes},
          {"first_sighting_s", Num(a.first_sighting_s)},
          {"predictions", predictions},
          {"stuck_firings", a.stuck_firings},
          {"holds_s", holds}};
}
AgentAccount AccountFrom(const json& j) {
  AgentAccount a;
  for (const auto& [m, s] : j.at("mode_time_s").items()) a.mode_time_s[m] = Num(s);
  a.first_sighting_s = Num(j.at("first_sighting_s"));
  for (const json& p : j.at("predictions")) {
    a.predictions.push_back({Num(p.at(0)), Num(p.at(1)), Vec2(Num(p.at(2)), Num(p.at(3)))});
  }
  a.stuck_firings = j.at("stuck_firings").get<int>();
  for (const json& h : j.at("holds_s")) a.holds_s.emplace_back(Num(h.at(0)), Num(h.at(1)));
  return a;
}

json MotionJson(const MotionFigures& m) {
  return {{"stalled_s", Num(m.stalled_s)},
          {"stalled_turning_s", Num(m.stalled_turning_s)},
          {"blocked_ticks", m.blocked_ticks},
          {"ticks", m.ticks}};
}
MotionFigures MotionFrom(const json& j) {
  MotionFigures m;
  m.stalled_s = Num(j.at("stalled_s"));
  // Journals written before the split have no such figure: unknown.
  m.stalled_turning_s = j.contains("stalled_turning_s") ? Num(j.at("stalled_turning_s"))
                                                        : std::numeric_limits<double>::quiet_NaN();
  m.blocked_ticks = j.at("blocked_ticks").get<int>();
  m.ticks = j.at("ticks").get<int>();
  return m;
}

}  // namespace

json RecordToJson(const EpisodeRecord& r, std::size_t index) {
  return {{"index", index},
          {"scenario", r.scenario},
          {"scenario_index", r.scenario_index},
          {"seed", r.seed},
          {"outcome", r.outcome},
          {"reason", r.reason},
          {"sim_time_s", Num(r.sim_time_s)},
          {"wall_time_s", Num(r.wall_time_s)},
          {"evader_goal_distance_in", Num(r.evader_goal_distance_in)},
          {"pursuer_evader_distance_in", Num(r.pursuer_evader_distance_in)},
          {"pursuer_path", PathJson(r.pursuer_path)},
          {"evader_path", PathJson(r.evader_path)},
          {"pursuer_blocked", Bits(r.pursuer_blocked)},
          {"evader_blocked", Bits(r.evader_blocked)},
          {"pursuer_motion", MotionJson(r.pursuer_motion)},
          {"evader_motion", MotionJson(r.evader_motion)},
          {"pursuer", AccountJson(r.pursuer)},
          {"evader", AccountJson(r.evader)}};
}

EpisodeRecord RecordFromJson(const json& j, std::size_t* index) {
  EpisodeRecord r;
  if (index) *index = j.at("index").get<std::size_t>();
  r.scenario = j.at("scenario").get<std::string>();
  r.scenario_index = j.at("scenario_index").get<int>();
  r.seed = j.at("seed").get<std::int64_t>();
  r.outcome = j.at("outcome").get<std::string>();
  r.reason = j.at("reason").get<std::string>();
  r.sim_time_s = Num(j.at("sim_time_s"));
  r.wall_time_s = Num(j.at("wall_time_s"));
  r.evader_goal_distance_in = Num(j.at("evader_goal_distance_in"));
  r.pursuer_evader_distance_in = Num(j.at("pursuer_evader_distance_in"));
  r.pursuer_path = PathFrom(j.at("pursuer_path"));
  r.evader_path = PathFrom(j.at("evader_path"));
  r.pursuer_blocked = BitsFrom(j.at("pursuer_blocked").get<std::string>());
  r.evader_blocked = BitsFrom(j.at("evader_blocked").get<std::string>());
  r.pursuer_motion = MotionFrom(j.at("pursuer_motion"));
  r.evader_motion = MotionFrom(j.at("evader_motion"));
  r.pursuer = AccountFrom(j.at("pursuer"));
  r.evader = AccountFrom(j.at("evader"));
  return r;
}

JournalContents ReadJournal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the journal");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JournalContents c;
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {  // a torn last line: the crash came mid-write
      c.torn_tail = true;
      break;
    }
    ++line_no;
    const std::string line = text.substr(start, nl - start);
    start = nl + 1;
    c.good_bytes = start;
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      throw InputError(path + ":" + std::to_string(line_no) + ": not a JSON line (" + e.what() +
                       ")");
    }
    if (line_no == 1) {
      if (!j.is_object() || !j.contains("pe_experiment_journal")) {
        throw InputError(path + ":1: not a pe_experiment journal header");
      }
      c.header = std::move(j);
      continue;
    }
    try {
      std::size_t index = 0;
      EpisodeRecord r = RecordFromJson(j, &index);
      c.records.emplace_back(index, std::move(r));
    } catch (const json::exception& e) {
      throw InputError(path + ":" + std::to_string(line_no) + ": not an episode record (" +
                       e.what() + ")");
    }
  }
  if (c.header.is_null() && !text.empty()) {
    throw InputError(path + ": the header line is incomplete (the run died as it started)");
  }
  return c;
}

JournalWriter::JournalWriter(const std::string& path, const json& header, std::size_t keep_bytes)
    : path_(path) {
  if (header.is_null()) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ >= 0 && ::ftruncate(fd_, static_cast<off_t>(keep_bytes)) != 0) {
      throw std::runtime_error(path + ": cannot cut the torn last line: " + std::strerror(errno));
    }
  } else {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) throw InputError(path + ": cannot write the journal: " + std::strerror(errno));
  if (!header.is_null()) WriteLine(header.dump());
  // The file's name in its folder must survive a crash too.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::Append(const json& line) { WriteLine(line.dump()); }

void JournalWriter::WriteLine(const std::string& text) {
  const std::string line = text + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t done = 0;
  while (done < line.size()) {  // one write(2) unless the kernel takes less
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path_ + ": journal write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) {
    throw std::runtime_error(path_ + ": journal fsync failed: " + std::strerror(errno));
  }
}

std::vector<std::string> HeaderDifferences(const json& a, const json& b, bool with_shard) {
  std::vector<std::string> out;
  const auto field = [](const json& h, const std::string& k) {
    return h.contains(k) ? h.at(k) : json(nullptr);
  };
  const auto differ = [&](const std::string& what, const json& x, const json& y) {
    if (x != y) out.push_back(what + ": " + x.dump() + " vs " + y.dump());
  };
  const json ea = field(a, "experiment"), eb = field(b, "experiment");
  differ("experiment file hash", field(ea, "sha256"), field(eb, "sha256"));
  differ("scenario file hashes", field(ea, "scenarios"), field(eb, "scenarios"));
  differ("commit", field(a, "commit"), field(b, "commit"));
  json ba = field(a, "binary"), bb = field(b, "binary");
  if (ba.is_object()) ba.erase("path");
  if (bb.is_object()) bb.erase("path");
  differ("binaries", ba, bb);
  const json fa = field(a, "flags"), fb = field(b, "flags");
  json keys = json::object();
  if (fa.is_object()) keys.update(fa);
  if (fb.is_object()) keys.update(fb);
  for (const auto& [k, v] : keys.items()) {
    differ("flag --" + k, field(fa, k), field(fb, k));
  }
  if (with_shard) differ("--shard", field(a, "shard"), field(b, "shard"));
  return out;
}

}  // namespace pe::experiment

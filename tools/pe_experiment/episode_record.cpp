#include "tools/pe_experiment/episode_record.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/stall_meter.hpp"

namespace pe::experiment {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

Vec2 PositionAt(const std::vector<TimedPoint>& path, double t_s) {
  if (t_s <= path.front().t_s) return path.front().p;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].t_s >= t_s) {
      const double span = path[i].t_s - path[i - 1].t_s;
      const double a = span > 0 ? (t_s - path[i - 1].t_s) / span : 1.0;
      return path[i - 1].p + a * (path[i].p - path[i - 1].p);
    }
  }
  return path.back().p;
}

}  // namespace

double EpisodeRecord::MeanPredictionErrorIn() const {
  if (evader_path.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  int n = 0;
  for (const auto& pr : pursuer.predictions) {
    if (pr.target_t_s > evader_path.back().t_s) continue;  // the episode ended first
    sum += (PositionAt(evader_path, pr.target_t_s) - pr.p).norm();
    ++n;
  }
  return n ? sum / n / kMetresPerInch : std::numeric_limits<double>::quiet_NaN();
}

void ReadTruthCsv(const std::string& path, const std::string& pursuer_id,
                  const std::string& evader_id, EpisodeRecord& record) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return;
  const std::vector<std::string> header = SplitCsv(line);
  int t_col = -1, px = -1, ex = -1, pb = -1, eb = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i] == "t_s") t_col = i;
    if (header[i] == pursuer_id + "_x_m") px = i;
    if (header[i] == evader_id + "_x_m") ex = i;
    if (header[i] == pursuer_id + "_blocked") pb = i;
    if (header[i] == evader_id + "_blocked") eb = i;
  }
  if (t_col < 0 || px < 0 || ex < 0) return;
  const int last_col = std::max({px + 2, ex + 2, pb, eb});
  while (std::getline(in, line)) {
    const std::vector<std::string> c = SplitCsv(line);
    if (static_cast<int>(c.size()) <= last_col) continue;
    const double t = std::stod(c[t_col]);
    record.pursuer_path.push_back(
        {t, Vec2(std::stod(c[px]), std::stod(c[px + 1])), std::stod(c[px + 2])});
    record.evader_path.push_back(
        {t, Vec2(std::stod(c[ex]), std::stod(c[ex + 1])), std::stod(c[ex + 2])});
    if (pb >= 0) record.pursuer_blocked.push_back(c[pb] == "1");
    if (eb >= 0) record.evader_blocked.push_back(c[eb] == "1");
  }
}

namespace {

bool InHold(const std::vector<std::pair<double, double>>& holds, double t_s) {
  // Sensor time stamps the frame a command answers; truth is one tick later: half a tick slack.
  constexpr double kSlackS = 0.03;
  for (const auto& [from, to] : holds) {
    if (t_s >= from - kSlackS && t_s <= to + kSlackS) return true;
  }
  return false;
}

MotionFigures Motion(const std::vector<TimedPoint>& path, const std::vector<bool>& blocked,
                     const AgentAccount& account, double top_speed_mps) {
  MotionFigures m;
  StallMeter meter(top_speed_mps);
  // Row 0 is the start pose (tick -1); the ticks follow.
  for (std::size_t i = 1; i < path.size(); ++i) {
    meter.Add(path[i].t_s, Pose2{path[i].p.x(), path[i].p.y(), path[i].theta_rad},
              InHold(account.holds_s, path[i].t_s));
    ++m.ticks;
    if (i < blocked.size() && blocked[i]) ++m.blocked_ticks;
  }
  m.stalled_s = meter.stalled_s();
  m.stalled_turning_s = meter.stalled_turning_s();
  return m;
}

}  // namespace

void ComputeMotion(double pursuer_top_speed_mps, double evader_top_speed_mps,
                   EpisodeRecord& record) {
  record.pursuer_motion =
      Motion(record.pursuer_path, record.pursuer_blocked, record.pursuer, pursuer_top_speed_mps);
  record.evader_motion =
      Motion(record.evader_path, record.evader_blocked, record.evader, evader_top_speed_mps);
}

AgentAccount ReadAgentSummary(const std::string& path) {
  AgentAccount a;
  std::ifstream in(path);
  if (!in) return a;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception&) {
    return a;
  }
  if (j.contains("mode_time_s")) {
    for (const auto& [mode, s] : j["mode_time_s"].items()) a.mode_time_s[mode] = s.get<double>();
  }
  a.first_sighting_s = j.value("first_sighting_s", -1.0);
  a.stuck_firings = j.value("stuck_firings", 0);
  if (j.contains("holds_s")) {
    for (const auto& h : j["holds_s"])
      a.holds_s.emplace_back(h[0].get<double>(), h[1].get<double>());
  }
  if (j.contains("predictions")) {
    for (const auto& p : j["predictions"]) {
      a.predictions.push_back({p.value("t_s", 0.0), p.value("target_t_s", 0.0),
                               Vec2(p.value("x_m", 0.0), p.value("y_m", 0.0))});
    }
  }
  return a;
}

}  // namespace pe::experiment

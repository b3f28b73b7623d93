#include "tools/pe_experiment/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "agent/behaviour/direct_evader.hpp"
#include "agent/behaviour/evader.hpp"
#include "agent/behaviour/naive_pursuer.hpp"
#include "agent/behaviour/pursuer.hpp"
#include "common/input_error.hpp"
#include "tools/pe_experiment/stats.hpp"

namespace pe::experiment {
namespace {

// The paper's Table I (Annas & Xiao), for comparison only.
struct PaperRow {
  double advantage_pct;
  int evader_wins;
  int pursuer_wins;
  double avg_time_s;
  double evader_goal_in;
  double pursuer_evader_in;
};
constexpr PaperRow kPaperTable[] = {{0, 33, 17, 23.548, 207.764, 151.894},
                                    {10, 29, 21, 32.779, 218.489, 192.051},
                                    {20, 32, 18, 29.542, 174.968, 179.980}};

std::ofstream OpenOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write");
  return out;
}

std::string Num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v;
  return s.str();
}

struct ScenarioSummary {
  std::string name;
  double advantage_pct = 0.0;
  int n = 0;
  int evader_wins = 0, pursuer_wins = 0, timeouts = 0, aborted = 0;
  Interval evader_win_rate, pursuer_win_rate, time_s;
  Interval evader_goal_all_in, evader_goal_lost_in, pursuer_evader_all_in, pursuer_evader_lost_in;
};

ScenarioSummary Summarise(const ScenarioEntry& entry, const std::vector<EpisodeRecord>& records) {
  ScenarioSummary s;
  s.name = entry.name;
  s.advantage_pct = entry.pursuer_speed_advantage_pct;
  std::vector<double> time, eg_all, eg_lost, pe_all, pe_lost;
  for (const EpisodeRecord& r : records) {
    if (r.scenario != entry.name) continue;
    ++s.n;
    if (r.outcome == "aborted" || r.outcome == "failed") {
      ++s.aborted;  // counted, never averaged in
      continue;
    }
    s.evader_wins += r.outcome == "evader_won";
    s.pursuer_wins += r.outcome == "pursuer_won";
    s.timeouts += r.outcome == "timeout";
    time.push_back(r.sim_time_s);
    eg_all.push_back(r.evader_goal_distance_in);
    pe_all.push_back(r.pursuer_evader_distance_in);
    if (r.outcome != "evader_won") eg_lost.push_back(r.evader_goal_distance_in);
    if (r.outcome != "pursuer_won") pe_lost.push_back(r.pursuer_evader_distance_in);
  }
  const int finished = s.n - s.aborted;
  s.evader_win_rate = WilsonInterval(s.evader_wins, finished);
  s.pursuer_win_rate = WilsonInterval(s.pursuer_wins, finished);
  s.time_s = MeanInterval(time);
  s.evader_goal_all_in = MeanInterval(eg_all);
  s.evader_goal_lost_in = MeanInterval(eg_lost);
  s.pursuer_evader_all_in = MeanInterval(pe_all);
  s.pursuer_evader_lost_in = MeanInterval(pe_lost);
  return s;
}

// #14's navigation figures of one role over a scenario's finished episodes: shares of the
// episodes' summed time (random walk, stalled) and ticks (blocked), firings per episode.
struct MotionSummary {
  double random_walk_share = 0.0;
  double stalled_share = 0.0;
  double blocked_share = 0.0;
  double firings_per_episode = 0.0;
};

MotionSummary SummariseMotion(const std::string& scenario,
                              const std::vector<EpisodeRecord>& records, bool pursuer) {
  MotionSummary m;
  double time_s = 0.0, walk_s = 0.0, stalled_s = 0.0;
  long ticks = 0, blocked = 0, firings = 0;
  int n = 0;
  for (const EpisodeRecord& r : records) {
    if (r.scenario != scenario || r.outcome == "aborted" || r.outcome == "failed") continue;
    const AgentAccount& a = pursuer ? r.pursuer : r.evader;
    const MotionFigures& f = pursuer ? r.pursuer_motion : r.evader_motion;
    ++n;
    time_s += r.sim_time_s;
    const auto it = a.mode_time_s.find("random_walk");
    walk_s += it == a.mode_time_s.end() ? 0.0 : it->second;
    stalled_s += f.stalled_s;
    ticks += f.ticks;
    blocked += f.blocked_ticks;
    firings += a.stuck_firings;
  }
  if (time_s > 0.0) {
    m.random_walk_share = walk_s / time_s;
    m.stalled_share = stalled_s / time_s;
  }
  if (ticks > 0) m.blocked_share = static_cast<double>(blocked) / ticks;
  if (n > 0) m.firings_per_episode = static_cast<double>(firings) / n;
  return m;
}

nlohmann::json MotionJson(const MotionSummary& m) {
  return {{"random_walk_share", m.random_walk_share},
          {"stalled_share", m.stalled_share},
          {"blocked_share", m.blocked_share},
          {"stuck_firings_per_episode", m.firings_per_episode}};
}

std::string CountCi(int count, const Interval& rate) {
  return std::to_string(count) + " [" + Num(rate.low * rate.n, 1) + ", " +
         Num(rate.high * rate.n, 1) + "]";
}

std::string MeanCi(const Interval& m, int precision = 1) {
  if (m.n == 0) return "-";
  return Num(m.value, precision) + " [" + Num(m.low, precision) + ", " + Num(m.high, precision) +
         "]";
}

nlohmann::json IntervalJson(const Interval& i) {
  return {{"value", i.value}, {"low", i.low}, {"high", i.high}, {"n", i.n}};
}

}  // namespace

std::vector<std::string> ModeNames(const std::vector<EpisodeRecord>& records, bool pursuer) {
  std::set<std::string> names;
  for (const EpisodeRecord& r : records) {
    for (const auto& [mode, s] : (pursuer ? r.pursuer : r.evader).mode_time_s) names.insert(mode);
  }
  return {names.begin(), names.end()};
}

std::vector<std::string> CsvModeNames(const std::vector<EpisodeRecord>& records, bool pursuer) {
  std::vector<std::string> names;
  const auto add = [&](std::string_view name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.emplace_back(name);
  };
  if (pursuer) {
    for (const std::string_view m : behaviour::PursuerBehaviour::kModeNames) add(m);
    for (const std::string_view m : behaviour::NaivePursuerBehaviour::kModeNames) add(m);
  } else {
    for (const std::string_view m : behaviour::EvaderBehaviour::kModeNames) add(m);
    for (const std::string_view m : behaviour::DirectEvaderBehaviour::kModeNames) add(m);
  }
  for (const std::string& m : ModeNames(records, pursuer)) add(m);  // a scripted policy's own
  return names;
}

void WriteEpisodesCsv(const std::vector<EpisodeRecord>& records, const std::string& path) {
  const auto pursuer_modes = CsvModeNames(records, true);
  const auto evader_modes = CsvModeNames(records, false);
  std::ofstream out = OpenOrThrow(path);
  out << "scenario,seed,outcome,sim_time_s,evader_goal_distance_in,pursuer_evader_distance_in";
  for (const auto& m : pursuer_modes) out << ",pursuer_" << m << "_s";
  for (const auto& m : evader_modes) out << ",evader_" << m << "_s";
  out << ",pursuer_first_sighting_s,evader_first_sighting_s,pursuer_mean_prediction_error_in,"
         "ticks,pursuer_stalled_s,evader_stalled_s,pursuer_blocked_ticks,evader_blocked_ticks,"
         "pursuer_stuck_firings,evader_stuck_firings,pursuer_stalled_turning_s,"
         "evader_stalled_turning_s,reason\n";
  for (const EpisodeRecord& r : records) {
    out << r.scenario << "," << r.seed << "," << r.outcome << "," << Num(r.sim_time_s) << ","
        << Num(r.evader_goal_distance_in) << "," << Num(r.pursuer_evader_distance_in);
    for (const auto& m : pursuer_modes) {
      const auto it = r.pursuer.mode_time_s.find(m);
      out << "," << Num(it == r.pursuer.mode_time_s.end() ? 0.0 : it->second);
    }
    for (const auto& m : evader_modes) {
      const auto it = r.evader.mode_time_s.find(m);
      out << "," << Num(it == r.evader.mode_time_s.end() ? 0.0 : it->second);
    }
    std::string reason = r.reason;
    for (char& ch : reason) {
      if (ch == ',' || ch == '\n' || ch == '"') ch = ' ';
    }
    out << "," << Num(r.pursuer.first_sighting_s) << "," << Num(r.evader.first_sighting_s) << ","
        << Num(r.MeanPredictionErrorIn()) << "," << r.pursuer_motion.ticks << ","
        << Num(r.pursuer_motion.stalled_s) << "," << Num(r.evader_motion.stalled_s) << ","
        << r.pursuer_motion.blocked_ticks << "," << r.evader_motion.blocked_ticks << ","
        << r.pursuer.stuck_firings << "," << r.evader.stuck_firings << ","
        << Num(r.pursuer_motion.stalled_turning_s) << "," << Num(r.evader_motion.stalled_turning_s)
        << "," << reason << "\n";
  }
}

std::string WriteTable1(const ExperimentConfig& config, const std::vector<EpisodeRecord>& records,
                        const std::string& dir, double wall_time_s, const std::string& wall_note) {
  std::vector<ScenarioSummary> rows;
  for (const ScenarioEntry& e : config.scenarios) rows.push_back(Summarise(e, records));

  std::ostringstream md;
  md << "# Table I: " << config.name << " (" << config.episodes << " episodes per scenario)\n\n";
  md << "Ours, with 95 % confidence intervals (Wilson for counts, percentile bootstrap for means). "
        "Distances are averaged over all finished episodes and over the lost ones only "
        "(evader to goal: episodes the evader did not win; pursuer to evader: episodes the "
        "pursuer did not win), since the paper does not say which it used.\n\n";
  md << "| Scen | Pursuer speed advantage | Evader wins | Pursuer wins | Timeouts | Aborted | "
        "Avg time (s) | Evader dist. to goal (in), all | ..., lost | Pursuer dist. to evader "
        "(in), all | ..., lost |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ScenarioSummary& s = rows[i];
    md << "| " << i + 1 << " " << s.name << " | " << Num(s.advantage_pct, 0) << " % | "
       << CountCi(s.evader_wins, s.evader_win_rate) << " | "
       << CountCi(s.pursuer_wins, s.pursuer_win_rate) << " | " << s.timeouts << " | " << s.aborted
       << " | " << MeanCi(s.time_s, 2) << " | " << MeanCi(s.evader_goal_all_in) << " | "
       << MeanCi(s.evader_goal_lost_in) << " | " << MeanCi(s.pursuer_evader_all_in) << " | "
       << MeanCi(s.pursuer_evader_lost_in) << " |\n";
  }
  md << "\nNavigation (#14; from ground truth; targets: random walk <= 5 %, stalled <= 3 % of "
        "each agent's time, blocked <= 1 % of ticks):\n\n";
  md << "| Scen | Pursuer random walk | Pursuer stalled | Pursuer blocked | Pursuer stuck "
        "firings / episode | Evader random walk | Evader stalled | Evader blocked | Evader stuck "
        "firings / episode |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const MotionSummary p = SummariseMotion(rows[i].name, records, true);
    const MotionSummary e = SummariseMotion(rows[i].name, records, false);
    md << "| " << i + 1 << " " << rows[i].name << " | " << Num(100 * p.random_walk_share, 1)
       << " % | " << Num(100 * p.stalled_share, 1) << " % | " << Num(100 * p.blocked_share, 2)
       << " % | " << Num(p.firings_per_episode, 2) << " | " << Num(100 * e.random_walk_share, 1)
       << " % | " << Num(100 * e.stalled_share, 1) << " % | " << Num(100 * e.blocked_share, 2)
       << " % | " << Num(e.firings_per_episode, 2) << " |\n";
  }
  md << "\nThe paper's Table I (50 episodes each, no intervals given):\n\n";
  md << "| Scen | Pursuer speed advantage | Evader wins | Pursuer wins | Avg time (s) | Evader "
        "dist. to goal (in) | Pursuer dist. to evader (in) |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < std::size(kPaperTable); ++i) {
    const PaperRow& p = kPaperTable[i];
    md << "| " << i + 1 << " | " << Num(p.advantage_pct, 0) << " % | " << p.evader_wins << " | "
       << p.pursuer_wins << " | " << Num(p.avg_time_s) << " | " << Num(p.evader_goal_in) << " | "
       << Num(p.pursuer_evader_in) << " |\n";
  }
  md << "\nNotes:\n\n";
  int aborted_total = 0;
  for (const auto& s : rows) aborted_total += s.aborted;
  md << "- Aborted or failed episodes: " << aborted_total
     << " (counted in their column, left out of the win rates and means; see episodes.csv for "
        "their reasons).\n";
  md << "- Behaviours: prediction " << (config.prediction ? "on" : "off") << ", smart seeding "
     << (config.smart_seeding ? "on" : "off") << ", flee " << (config.flee ? "on" : "off") << ".\n";
  md << "- " << wall_note << ": " << Num(wall_time_s, 1) << " s.\n";
  {
    std::ofstream out = OpenOrThrow(dir + "/table1.md");
    out << md.str();
  }

  std::ofstream csv = OpenOrThrow(dir + "/table1.csv");
  csv << "scenario,pursuer_speed_advantage_pct,episodes,evader_wins,evader_wins_low,"
         "evader_wins_high,pursuer_wins,pursuer_wins_low,pursuer_wins_high,timeouts,aborted,"
         "avg_time_s,avg_time_low,avg_time_high,evader_goal_all_in,evader_goal_lost_in,"
         "pursuer_evader_all_in,pursuer_evader_lost_in\n";
  nlohmann::json json;
  json["experiment"] = config.name;
  json["episodes_per_scenario"] = config.episodes;
  json["wall_time_s"] = wall_time_s;
  for (const ScenarioSummary& s : rows) {
    const int finished = s.n - s.aborted;
    csv << s.name << "," << s.advantage_pct << "," << s.n << "," << s.evader_wins << ","
        << Num(s.evader_win_rate.low * finished) << "," << Num(s.evader_win_rate.high * finished)
        << "," << s.pursuer_wins << "," << Num(s.pursuer_win_rate.low * finished) << ","
        << Num(s.pursuer_win_rate.high * finished) << "," << s.timeouts << "," << s.aborted << ","
        << Num(s.time_s.value) << "," << Num(s.time_s.low) << "," << Num(s.time_s.high) << ","
        << Num(s.evader_goal_all_in.value) << "," << Num(s.evader_goal_lost_in.value) << ","
        << Num(s.pursuer_evader_all_in.value) << "," << Num(s.pursuer_evader_lost_in.value) << "\n";
    json["scenarios"].push_back(
        {{"name", s.name},
         {"pursuer_speed_advantage_pct", s.advantage_pct},
         {"episodes", s.n},
         {"evader_wins", s.evader_wins},
         {"pursuer_wins", s.pursuer_wins},
         {"timeouts", s.timeouts},
         {"aborted", s.aborted},
         {"evader_win_rate", IntervalJson(s.evader_win_rate)},
         {"pursuer_win_rate", IntervalJson(s.pursuer_win_rate)},
         {"avg_time_s", IntervalJson(s.time_s)},
         {"evader_goal_all_in", IntervalJson(s.evader_goal_all_in)},
         {"evader_goal_lost_in", IntervalJson(s.evader_goal_lost_in)},
         {"pursuer_evader_all_in", IntervalJson(s.pursuer_evader_all_in)},
         {"pursuer_evader_lost_in", IntervalJson(s.pursuer_evader_lost_in)},
         {"pursuer_motion", MotionJson(SummariseMotion(s.name, records, true))},
         {"evader_motion", MotionJson(SummariseMotion(s.name, records, false))}});
  }
  for (const PaperRow& p : kPaperTable) {
    json["paper"].push_back({{"pursuer_speed_advantage_pct", p.advantage_pct},
                             {"evader_wins", p.evader_wins},
                             {"pursuer_wins", p.pursuer_wins},
                             {"avg_time_s", p.avg_time_s},
                             {"evader_goal_in", p.evader_goal_in},
                             {"pursuer_evader_in", p.pursuer_evader_in}});
  }
  std::ofstream js = OpenOrThrow(dir + "/table1.json");
  js << json.dump(2) << "\n";
  return md.str();
}

}  // namespace pe::experiment

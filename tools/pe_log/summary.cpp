#include "tools/pe_log/summary.hpp"

#include <sstream>

#include "common/geometry.hpp"

namespace pe::logs {
namespace {

// pe_sim prints its result line with 10 significant digits.
double Sig10(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return std::stod(o.str());
}

}  // namespace

nlohmann::json Summarize(const EpisodeLog& log) {
  nlohmann::json j;
  const pe::episode_status_t* status = log.FinalEpisode();
  const bool complete = status != nullptr;
  if (!complete && !log.episodes().empty()) status = &log.episodes().back();
  if (status != nullptr) {
    j["outcome"] = status->outcome;
    j["reason"] = status->reason;
    j["sim_time_s"] = Sig10(status->elapsed_s);
    j["ticks"] = status->tick;
    j["evader_goal_distance_in"] = Sig10(status->evader_goal_distance_m / kMetresPerInch);
    j["pursuer_evader_distance_in"] = Sig10(status->pursuer_evader_distance_m / kMetresPerInch);
  } else {
    j["outcome"] = "unknown";
  }
  j["complete"] = complete;
  if (const auto& p = log.provenance()) {
    j["seed"] = p->seed;
    j["nonce"] = p->nonce;
    j["clock_mode"] = p->clock_mode;
    j["scenario"] = p->scenario_path;
    j["git_commit"] = p->git_commit;
  }
  nlohmann::json modes = nlohmann::json::object();
  nlohmann::json last_mode = nlohmann::json::object();
  for (const auto& [id, list] : log.telemetry()) {
    if (list.empty()) continue;
    const pe::agent_telemetry_t& t = list.back();
    nlohmann::json m = nlohmann::json::object();
    for (std::size_t i = 0; i < t.mode_names.size() && i < t.mode_time_s.size(); ++i) {
      m[t.mode_names[i]] = Sig10(t.mode_time_s[i]);
    }
    modes[id] = m;
    last_mode[id] = t.mode;
  }
  j["mode_time_s"] = modes;
  j["last_mode"] = last_mode;
  const LogCounts& c = log.counts();
  j["log"] = {{"events", c.events},
              {"used", c.used},
              {"undecodable", c.undecodable},
              {"foreign", c.foreign},
              {"other_channels", c.other_channels},
              {"skipped", c.skipped}};
  return j;
}

}  // namespace pe::logs

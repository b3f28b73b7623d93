// pe_bench_explore: how much of the map the pursuer sees when it explores alone (issue 4).
//   pe_bench_explore [--scenario FILE] [--seeds N] [--duration S] [--every S] [--first-seed K]
//
// Runs the simulator core and the agent firmware in one process, in lockstep, without LCM: the
// pursuer of the scenario alone (its evader is moved far outside the map, so nothing is ever in
// sight), for three exploration behaviours driving the same firmware (mapping, planner, motor
// control, Algorithm 2):
//   ours         the paper's pursuer behaviour (maximum-visibility explore, Algorithm 3)
//   random_walk  the firmware's reactive random walk, all the time
//   frontier     nearest-frontier exploration (Yamauchi 1997, agent/behaviour/frontier.hpp)
// Coverage = the pursuer's belief cells known free / the true map's free cells. Prints the mean
// coverage (over the seeds) against simulated time, then, as its last line, one JSON object: the
// three mean coverages at --duration with their standard errors, the agent's CPU time per tick
// and the behaviour's per decision (status figures: max, 99th percentile, median), and the
// settings.
// Deterministic: the same flags give the same coverages. Bad flags or files: a message, exit 2.

#include <CLI/CLI.hpp>
#include <optional>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/adapters/behaviour_adapters.hpp"
#include "agent/behaviour/frontier.hpp"
#include "agent/config.hpp"
#include "agent/firmware.hpp"
#include "agent/parts.hpp"
#include "agent/settings_schema.hpp"
#include "agent/tasks/planner_task.hpp"
#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "simulator/simulation.hpp"
#include "tools/launch/agent_configs.hpp"

namespace pe::bench {
namespace {

enum class Method { kOurs = 0, kRandomWalk = 1, kFrontier = 2 };
constexpr std::array<const char*, 3> kMethodNames = {"ours", "random_walk", "frontier"};

// The random-walk baseline: the firmware's reactive wandering, always on.
class RandomWalkBehaviour : public agent::Behaviour {
 public:
  std::vector<std::string> ModeNames() const override { return {"random_walk"}; }
  agent::BehaviourDecision Decide(const agent::BehaviourInput&) override {
    agent::BehaviourDecision d;
    d.mode = "random_walk";
    d.random_walk = true;
    return d;
  }
};

// The frontier baseline behind the firmware's Behaviour seam.
class FrontierAdapter : public agent::Behaviour {
 public:
  explicit FrontierAdapter(const agent::AgentConfig& config) : layer_(SettingsFor(config)) {}
  std::vector<std::string> ModeNames() const override {
    return {layer_.ModeNames().begin(), layer_.ModeNames().end()};
  }
  agent::BehaviourDecision Decide(const agent::BehaviourInput& in) override {
    const behaviour::BehaviourOutput out =
        layer_.Step({in.now_s, in.pose, in.belief, std::nullopt, in.stuck, in.target_reached,
                     in.target_unreachable});
    agent::BehaviourDecision d;
    d.mode = std::string(out.mode_name);
    d.goal = out.goal;
    d.random_walk = out.random_walk;
    return d;
  }

 private:
  static behaviour::FrontierSettings SettingsFor(const agent::AgentConfig& config) {
    behaviour::FrontierSettings s;
    const behaviour::PursuerSettings p = agent::PursuerSettingsFor(config);
    s.seeds = p.seeds;  // the same clearances as the pursuer's seeds
    s.rechoose_hz = p.rechoose_hz;
    s.arrive_radius_m = p.arrive_radius_m;
    s.random_walk_s = p.random_walk_s;
    return s;
  }
  behaviour::FrontierBehaviour layer_;
};

// This thread's CPU time [ms]: a fair figure on a shared machine (wall time counts other
// processes' turns).
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// Wraps a behaviour and records the CPU time of each decision (the behaviour's share of a tick).
class TimedBehaviour : public agent::Behaviour {
 public:
  TimedBehaviour(std::unique_ptr<agent::Behaviour> inner, std::vector<double>& ms)
      : inner_(std::move(inner)), ms_(ms) {}
  std::vector<std::string> ModeNames() const override { return inner_->ModeNames(); }
  agent::BehaviourDecision Decide(const agent::BehaviourInput& in) override {
    const double t0 = ThreadCpuMs();
    agent::BehaviourDecision d = inner_->Decide(in);
    ms_.push_back(ThreadCpuMs() - t0);
    return d;
  }

 private:
  std::unique_ptr<agent::Behaviour> inner_;
  std::vector<double>& ms_;
};

agent::FirmwareParts PartsFor(Method m, const agent::AgentConfig& config) {
  switch (m) {
    case Method::kOurs:
      return agent::MakeFirmwareParts(config);
    case Method::kRandomWalk:
      return {std::make_unique<RandomWalkBehaviour>(), nullptr};
    case Method::kFrontier:
      return {std::make_unique<FrontierAdapter>(config),
              std::make_unique<agent::PlannerTask>(config)};
  }
  return {};
}

agent::SensorFrame ToFrame(const pe::sensor_frame_t& m) {
  agent::SensorFrame f;
  f.nonce = m.nonce;
  f.utime_us = m.utime;
  f.tick = m.tick;
  f.robot_id = m.robot_id;
  f.pose = {m.x, m.y, m.theta};
  for (int i = 0; i < 3; ++i) f.ranges[i] = {m.range_angle[i], m.range_distance[i], m.range_max[i]};
  const std::size_t n = static_cast<std::size_t>(std::max<std::int16_t>(0, m.num_rays));
  f.rays.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    agent::VisionRay& r = f.rays[i];
    r.angle_rad = m.ray_angle[i];
    r.distance_m = m.ray_distance[i];
    r.hit = static_cast<agent::RayHit>(m.ray_hit[i]);
    r.robot_class = static_cast<agent::RobotClass>(m.ray_class[i]);
    r.robot_index = m.ray_robot[i];
  }
  f.robot_ids = m.robot_ids;
  f.vision_range_m = m.vision_range;
  return f;
}

// Share of the true map's free cells that the belief knows as free.
double Coverage(const OccupancyGrid& truth, const OccupancyGrid& belief, std::size_t free_cells) {
  std::size_t seen = 0;
  const auto& t = truth.cells();
  const auto& b = belief.cells();
  for (std::size_t i = 0; i < t.size(); ++i) seen += t[i] != Cell::kOccupied && b[i] == Cell::kFree;
  return static_cast<double>(seen) / static_cast<double>(free_cells);
}

struct Run {
  std::vector<double> coverage;      // at every sample time
  double final_coverage = 0.0;       // at the end
  std::vector<double> step_ms;       // agent step CPU time per tick
  std::vector<double> behaviour_ms;  // behaviour decision CPU time per decision
};

Run RunOne(Method m, const Scenario& scenario, const OccupancyGrid& truth, std::size_t free_cells,
           std::int64_t seed, int ticks, int sample_every_ticks) {
  const agent::AgentConfig config = launch::AgentConfigFor(
      scenario, scenario.robots[static_cast<std::size_t>(scenario.pursuer_index())], truth, seed);
  Run run;
  agent::FirmwareParts parts = PartsFor(m, config);
  parts.behaviour = std::make_unique<TimedBehaviour>(std::move(parts.behaviour), run.behaviour_ms);
  agent::Firmware fw(config, std::nullopt, std::move(parts));
  sim::Simulation sim(scenario, truth, /*nonce=*/seed + 1);
  const int pursuer = scenario.pursuer_index();
  std::vector<sim::WheelCommand> commands(scenario.robots.size());
  pe::sensor_frame_t msg;
  run.step_ms.reserve(static_cast<std::size_t>(ticks));
  for (int k = 0; k < ticks; ++k) {
    sim.FillFrame(pursuer, msg);
    const agent::SensorFrame frame = ToFrame(msg);
    const double t0 = ThreadCpuMs();
    const agent::MotorCommand cmd = fw.Step(frame);
    run.step_ms.push_back(ThreadCpuMs() - t0);
    commands[static_cast<std::size_t>(pursuer)] = {cmd.wheels.left, cmd.wheels.right};
    sim.Step(commands);
    if ((k + 1) % sample_every_ticks == 0) {
      run.coverage.push_back(Coverage(truth, fw.state().belief, free_cells));
    }
  }
  run.final_coverage = Coverage(truth, fw.state().belief, free_cells);
  return run;
}

struct Stats {
  double mean = 0.0;
  double se = 0.0;  // standard error of the mean
};

Stats MeanSe(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  for (const double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() < 2) return s;
  double ss = 0.0;
  for (const double x : v) ss += (x - s.mean) * (x - s.mean);
  s.se = std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  return s;
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

int Main(int argc, char** argv) {
  CLI::App app{"pe_bench_explore: exploration coverage of the pursuer alone"};
  std::string scenario_path = std::string(PE_SOURCE_DIR) + "/maps/scenarios/arena_0pct.yaml";
  int seeds = 10;
  std::int64_t first_seed = 1;
  double duration_s = 60.0;
  double every_s = 5.0;
  app.add_option("--scenario", scenario_path, "scenario YAML (its pursuer explores alone)");
  app.add_option("--seeds", seeds, "episodes per method (seeds first-seed, first-seed + 1, ...)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", first_seed, "first episode seed")->check(CLI::Range(0, 1 << 30));
  app.add_option("--duration", duration_s, "simulated seconds per episode")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--every", every_s, "print the coverage every this many simulated seconds")
      ->check(CLI::Range(0.05, 3600.0));
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;

  Scenario scenario = LoadScenario(scenario_path);
  const MapData map = LoadMap(scenario.map_path);
  CheckScenarioOnMap(scenario, map.grid);
  const OccupancyGrid& truth = map.grid;
  // The pursuer alone: every evader far outside the map (out of every sensor's range), and no
  // episode end before the duration.
  for (RobotSpec& r : scenario.robots) {
    if (r.role == Role::kEvader) r.start = Pose2{-1000.0, -1000.0, 0.0};
  }
  scenario.time_limit_s = duration_s + 10.0;
  std::size_t free_cells = 0;
  for (const Cell c : truth.cells()) free_cells += c != Cell::kOccupied;
  if (free_cells == 0) throw InputError(scenario.map_path + ": the map has no free cell");

  // The pursuer's configuration as the launcher writes it (the agent's defaults, the scenario's
  // body and sensors), printed before the runs.
  const agent::AgentConfig pursuer_config = launch::AgentConfigFor(
      scenario, scenario.robots[static_cast<std::size_t>(scenario.pursuer_index())], truth,
      first_seed);
  std::printf("# agent settings: %s; map %s\n",
              agent::SettingValuesLine(agent::SettingValues(pursuer_config)).c_str(),
              scenario.map_path.c_str());
  std::fflush(stdout);
  const int ticks = static_cast<int>(std::llround(duration_s * scenario.tick_hz));
  const int every_ticks = std::max(1, static_cast<int>(std::llround(every_s * scenario.tick_hz)));
  const int samples = ticks / every_ticks;
  // coverage[method][sample][seed]
  std::vector<std::vector<std::vector<double>>> coverage(
      3, std::vector<std::vector<double>>(static_cast<std::size_t>(samples)));
  std::vector<double> final_cov[3];
  std::vector<double> step_ms[3];
  std::vector<double> behaviour_ms[3];
  const auto wall0 = std::chrono::steady_clock::now();
  for (int mi = 0; mi < 3; ++mi) {
    for (int i = 0; i < seeds; ++i) {
      const std::int64_t seed = first_seed + i;
      const Run run =
          RunOne(static_cast<Method>(mi), scenario, truth, free_cells, seed, ticks, every_ticks);
      for (int s = 0; s < samples; ++s) {
        coverage[mi][static_cast<std::size_t>(s)].push_back(
            run.coverage[static_cast<std::size_t>(s)]);
      }
      final_cov[mi].push_back(run.final_coverage);
      step_ms[mi].insert(step_ms[mi].end(), run.step_ms.begin(), run.step_ms.end());
      behaviour_ms[mi].insert(behaviour_ms[mi].end(), run.behaviour_ms.begin(),
                              run.behaviour_ms.end());
      std::fprintf(stderr, "%s seed %lld: coverage %.3f at %.0f s\n", kMethodNames[mi],
                   static_cast<long long>(seed), run.final_coverage, duration_s);
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::printf("# pe_bench_explore: %s, %d seeds from %lld, %.0f s simulated per episode\n",
              scenario_path.c_str(), seeds, static_cast<long long>(first_seed), duration_s);
  std::printf("# mean share of the free area seen (standard error)\n");
  std::printf("%8s  %16s  %16s  %16s\n", "t_s", "ours", "random_walk", "frontier");
  for (int s = 0; s < samples; ++s) {
    std::printf("%8.1f", (s + 1) * every_ticks / scenario.tick_hz);
    for (int mi = 0; mi < 3; ++mi) {
      const Stats st = MeanSe(coverage[mi][static_cast<std::size_t>(s)]);
      std::printf("  %8.4f (%.4f)", st.mean, st.se);
    }
    std::printf("\n");
  }
  nlohmann::json j;
  Stats st[3];
  for (int mi = 0; mi < 3; ++mi) {
    st[mi] = MeanSe(final_cov[mi]);
    j[kMethodNames[mi]] = st[mi].mean;
    j[std::string(kMethodNames[mi]) + "_se"] = st[mi].se;
    j["agent_step_ms"][kMethodNames[mi]] = {{"max", Percentile(step_ms[mi], 1.0)},
                                            {"p99", Percentile(step_ms[mi], 0.99)},
                                            {"median", Percentile(step_ms[mi], 0.5)}};
    j["behaviour_ms"][kMethodNames[mi]] = {{"max", Percentile(behaviour_ms[mi], 1.0)},
                                           {"p99", Percentile(behaviour_ms[mi], 0.99)},
                                           {"median", Percentile(behaviour_ms[mi], 0.5)}};
  }
  // How many standard errors (of the difference) ours leads by.
  const auto lead = [&](int a, int b) {
    const double se = std::hypot(st[a].se, st[b].se);
    return se > 0.0 ? (st[a].mean - st[b].mean) / se : 0.0;
  };
  j["ours_vs_random_walk_se"] = lead(0, 1);
  j["ours_vs_frontier_se"] = lead(0, 2);
  j["target_met"] = st[0].mean - st[1].mean >= 3.0 * std::max(st[0].se, st[1].se);
  j["settings"] = {
      {"scenario", scenario_path},
      {"map", scenario.map_path},
      {"map_cells", std::to_string(truth.width()) + "x" + std::to_string(truth.height())},
      {"free_cells", free_cells},
      {"seeds", seeds},
      {"first_seed", first_seed},
      {"duration_s", duration_s},
      {"tick_hz", scenario.tick_hz},
      {"physics_substeps", scenario.physics_substeps},
      {"vision_rays", scenario.sensors.vision_rays},
      {"vision_range_m", scenario.sensors.vision_range_m},
      {"planner_population", pursuer_config.planner.settings.population},
      {"planner_cycles_per_tick", pursuer_config.planner.cycles_per_tick},
      {"planner_clearance_margin_m", pursuer_config.planner.settings.clearance_margin_m},
      {"explore_seeds", pursuer_config.behaviour.explore_seeds},
      {"seed_rays", pursuer_config.behaviour.seed_rays},
      {"wall_s", wall_s}};
  std::printf("%s\n", j.dump().c_str());
  return 0;
}

}  // namespace
}  // namespace pe::bench

int main(int argc, char** argv) {
  try {
    return pe::bench::Main(argc, argv);
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_explore: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
}

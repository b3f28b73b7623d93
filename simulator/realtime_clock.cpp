#include "simulator/realtime_clock.hpp"

#include <algorithm>
#include <sstream>

namespace pe::sim {

double AnsweredAgeS(const Simulation& sim, std::int64_t latest_tick) {
  return static_cast<double>(sim.tick() - latest_tick) * sim.world().scenario().tick_s();
}

std::string SilentAgents(const Simulation& sim, const std::vector<std::int64_t>& latest_tick,
                         double timeout_s) {
  std::string out;
  for (std::size_t r = 0; r < latest_tick.size(); ++r) {
    const double age_s = AnsweredAgeS(sim, latest_tick[r]);
    if (age_s <= timeout_s) continue;
    std::ostringstream one;
    one << "robot " << sim.world().scenario().robots[r].id << " silent for " << age_s << " s ("
        << (latest_tick[r] < 0 ? std::string("no command yet")
                               : "newest command answers tick " + std::to_string(latest_tick[r]))
        << ")";
    out += (out.empty() ? "" : "; ") + one.str();
  }
  return out;
}

void RunRealtime(Simulation& sim, Link& link, const RealtimeSettings& settings) {
  using Clock = std::chrono::steady_clock;
  const auto nu = static_cast<std::size_t>(sim.world().num_robots());
  std::vector<pe::sensor_frame_t> frames(nu);
  std::vector<WheelCommand> latest(nu);
  std::vector<std::int64_t> latest_tick(nu, -1);
  std::vector<WheelCommand> applied(nu);

  link.bus().SetCommandHandler([&](int robot, const pe::motor_command_t* msg) {
    const std::optional<WheelCommand> cmd = link.Accept(msg);
    if (!cmd || sim.state().over()) return;
    if (const std::optional<std::string> why = link.WrongSeed(robot, *msg)) {
      sim.Abort(*why);
      return;
    }
    const auto r = static_cast<std::size_t>(robot);
    if (msg->tick > sim.tick() || msg->tick < latest_tick[r]) {
      link.Reject();  // from the future, or older than one already applied
      return;
    }
    latest[r] = *cmd;
    latest_tick[r] = msg->tick;
    link.CountAccepted();
  });

  const double tick_s = sim.world().scenario().tick_s();
  const auto period = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(tick_s / settings.speed));
  TickReporter reporter;
  Clock::time_point next = Clock::now();
  bool stop = false;
  while (!sim.state().over() && !stop) {
    for (std::size_t r = 0; r < nu; ++r) {
      sim.FillFrame(static_cast<int>(r), frames[r]);
      link.SendFrame(static_cast<int>(r), frames[r], false);
    }
    next += period;
    for (Clock::time_point now = Clock::now(); now < next && !sim.state().over();
         now = Clock::now()) {
      if (!link.bus().Poll(std::chrono::duration_cast<std::chrono::microseconds>(next - now))) {
        stop = true;
        break;
      }
    }
    if (stop || sim.state().over()) break;  // a command may have ended it (the seed handshake)
    for (std::size_t r = 0; r < nu; ++r) {
      // The age of what the command answers, not of its arrival: an agent that answers old frames
      // steers from where the robot was, and a robot driven so must stop as a silent one does.
      const bool fresh =
          latest_tick[r] >= 0 && AnsweredAgeS(sim, latest_tick[r]) < settings.watchdog_s;
      applied[r] = fresh ? latest[r] : WheelCommand{};
    }
    const std::string silent = SilentAgents(sim, latest_tick, settings.agent_timeout_s);
    if (!silent.empty() && settings.abort_on_silent_agent) {
      sim.Abort(silent);
      break;
    }
    reporter.set_note(silent);
    sim.Step(applied);
    reporter.AfterStep(sim, link);
    // Never try to catch up by more than one tick after a stall.
    next = std::max(next, Clock::now() - period);
  }
  if (stop) sim.Abort("interrupted");
  link.bus().SetCommandHandler(nullptr);
}

}  // namespace pe::sim

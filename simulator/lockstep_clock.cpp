#include "simulator/lockstep_clock.hpp"

#include <algorithm>
#include <optional>
#include <sstream>

namespace pe::sim {

LockstepTiming RunLockstep(Simulation& sim, Link& link, const LockstepSettings& settings) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point entered = Clock::now();
  std::optional<Clock::time_point> first_answered;
  const auto to_dur = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const int n = sim.world().num_robots();
  const auto nu = static_cast<std::size_t>(n);
  std::vector<pe::sensor_frame_t> frames(nu);
  std::vector<WheelCommand> commands(nu);
  std::vector<char> answered(nu, 0);
  std::vector<Clock::time_point> last_sent(nu);
  int pending = 0;
  std::int64_t tick = 0;

  link.bus().SetCommandHandler([&](int robot, const pe::motor_command_t* msg) {
    const std::optional<WheelCommand> cmd = link.Accept(msg);
    if (!cmd || sim.state().over()) return;
    if (const std::optional<std::string> why = link.WrongSeed(robot, *msg)) {
      sim.Abort(*why);
      return;
    }
    const auto r = static_cast<std::size_t>(robot);
    if (msg->tick != tick) {
      // A late answer to an earlier tick (after a resend) is expected; anything else is wrong.
      if (msg->tick > tick || msg->tick < tick - 1) link.Reject();
      return;
    }
    if (answered[r]) return;  // duplicate answer for this tick
    answered[r] = 1;
    commands[r] = *cmd;
    --pending;
    link.CountAccepted();
  });

  TickReporter reporter;
  const auto resend = to_dur(settings.resend_s);
  while (!sim.state().over()) {
    tick = sim.tick();
    const Clock::time_point start = Clock::now();
    const auto limit = to_dur(tick == 0 ? settings.startup_timeout_s : settings.silence_timeout_s);
    for (std::size_t r = 0; r < nu; ++r) {
      sim.FillFrame(static_cast<int>(r), frames[r]);
      answered[r] = 0;
      link.SendFrame(static_cast<int>(r), frames[r], false);
      last_sent[r] = Clock::now();
    }
    pending = n;
    bool stop = false;
    while (pending > 0) {
      Clock::time_point now = Clock::now();
      if (now - start >= limit) {
        std::ostringstream why;
        why << "robot";
        for (std::size_t r = 0; r < nu; ++r) {
          if (!answered[r]) why << " " << sim.world().scenario().robots[r].id;
        }
        why << " silent for " << std::chrono::duration<double>(now - start).count()
            << " s (no command for tick " << tick << ")";
        sim.Abort(why.str());
        break;
      }
      Clock::time_point wake = start + limit;
      for (std::size_t r = 0; r < nu; ++r) {
        if (!answered[r]) wake = std::min(wake, last_sent[r] + resend);
      }
      const auto wait = std::chrono::duration_cast<std::chrono::microseconds>(wake - now);
      if (!link.bus().Poll(std::max(wait, std::chrono::microseconds(0)))) {
        stop = true;
        break;
      }
      if (sim.state().over()) break;  // a command ended it (the seed handshake)
      // Resend what is still unanswered once its wait is over (after polling, so that answers
      // already queued are seen first).
      now = Clock::now();
      for (std::size_t r = 0; r < nu && pending > 0; ++r) {
        if (answered[r] || now - last_sent[r] < resend) continue;
        link.SendFrame(static_cast<int>(r), frames[r], true);
        last_sent[r] = now;
      }
    }
    if (stop) {
      sim.Abort("interrupted");
      break;
    }
    if (!first_answered && pending == 0) first_answered = Clock::now();
    if (sim.state().over()) break;
    sim.Step(commands);
    reporter.AfterStep(sim, link);
  }
  link.bus().SetCommandHandler(nullptr);
  const Clock::time_point end = Clock::now();
  const Clock::time_point ticks_from = first_answered.value_or(end);
  return {std::chrono::duration<double>(ticks_from - entered).count(),
          std::chrono::duration<double>(end - ticks_from).count()};
}

}  // namespace pe::sim

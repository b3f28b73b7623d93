// pe_relay --in URL_A --out URL_B [--drop P] [--dup P] [--reorder P] [--seed N] [--hold-ms MS]
// Forwards every LCM channel both ways between two LCM URLs, dropping, duplicating and
// reordering messages: a lossy bus in user space (tests run the simulator on one URL and the
// agents on the other). Ends on SIGINT/SIGTERM and prints its counters as one JSON line.

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>
#include <optional>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string_view>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/pe_relay/echo_filter.hpp"
#include "tools/pe_relay/lossy_link.hpp"

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kQueueCapacity = 10000;  // LCM's default of 30 would drop silently under bursts

// One side of the relay: its LCM instance, the echo filter for what we publish on it, and the
// lossy link that carries its messages to the other side.
struct Side {
  std::string name;
  std::unique_ptr<lcm::LCM> lcm;
  pe::relay::EchoFilter echoes;
  std::unique_ptr<pe::relay::LossyLink> link;  // messages heard here, going to `other`
  Side* other = nullptr;
  Clock::time_point held_since{};

  void Publish(const pe::relay::Message& m) {
    echoes.Published(m.channel, m.payload);
    lcm->publish(m.channel, m.payload.data(), static_cast<unsigned int>(m.payload.size()));
  }
  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const std::string_view payload(static_cast<const char*>(rbuf->data), rbuf->data_size);
    if (echoes.IsEcho(channel, payload)) return;
    const bool was_holding = link->holding();
    for (const auto& m : link->Push({channel, std::string(payload)})) other->Publish(m);
    if (!was_holding && link->holding()) held_since = Clock::now();
  }
};

nlohmann::json CountersJson(const pe::relay::LinkCounters& c) {
  return {{"received", c.received},
          {"forwarded", c.forwarded},
          {"dropped", c.dropped},
          {"duplicated", c.duplicated},
          {"reordered", c.reordered}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lossy LCM relay: forwards every channel both ways between two LCM URLs"};
  std::string in_url, out_url;
  pe::relay::FaultRates rates;
  std::uint64_t seed = 1;
  int hold_ms = 20;
  bool quiet = false;
  app.add_option("--in", in_url, "LCM URL of side A (e.g. the simulator's)")->required();
  app.add_option("--out", out_url, "LCM URL of side B (e.g. the agents')")->required();
  app.add_option("--drop", rates.drop_p, "Probability of dropping a message")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--dup", rates.dup_p, "Probability of sending a message twice")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--reorder", rates.reorder_p,
                 "Probability of holding a message back until after the next one")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--seed", seed, "Seed of the fault generator")
      ->check(pe::SeedCheck())
      ->capture_default_str();
  app.add_option("--hold-ms", hold_ms, "Longest wait for a held message's follower [ms]")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_flag("--quiet", quiet, "No start-up line on stderr");
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  if (in_url == out_url) {
    std::cerr << "pe_relay: --in and --out are the same URL '" << in_url << "'\n";
    return pe::kExitBadInput;
  }

  // Signals arrive through a file descriptor, polled with the two LCM sockets.
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, nullptr);
  const int sig_fd = signalfd(-1, &mask, SFD_CLOEXEC);

  Side a, b;
  a.name = "in";
  a.lcm = std::make_unique<lcm::LCM>(in_url);
  b.name = "out";
  b.lcm = std::make_unique<lcm::LCM>(out_url);
  for (Side* s : {&a, &b}) {
    if (!s->lcm->good()) {
      std::cerr << "pe_relay: --" << s->name << ": cannot start LCM on '"
                << (s->name == "in" ? in_url : out_url)
                << "' (a valid udpm:// URL with a multicast route is needed)\n";
      return pe::kExitBadInput;
    }
  }
  a.other = &b;
  b.other = &a;
  a.link = std::make_unique<pe::relay::LossyLink>(rates, seed);
  b.link = std::make_unique<pe::relay::LossyLink>(rates, seed ^ 0x9e3779b97f4a7c15ULL);
  for (Side* s : {&a, &b}) {
    // A raw function subscription (UBSan's vptr check trips on LCM 1.3.1's member handlers).
    s->lcm
        ->subscribeFunction(
            ".*",
            +[](const lcm::ReceiveBuffer* rbuf, const std::string& channel, Side* side) {
              side->OnMessage(rbuf, channel);
            },
            s)
        ->setQueueCapacity(kQueueCapacity);
  }
  if (!quiet) std::cerr << "pe_relay: " << in_url << " <-> " << out_url << "\n";

  const auto hold = std::chrono::milliseconds(hold_ms);
  bool running = true;
  while (running) {
    pollfd fds[3] = {
        {a.lcm->getFileno(), POLLIN, 0}, {b.lcm->getFileno(), POLLIN, 0}, {sig_fd, POLLIN, 0}};
    const int n = poll(fds, 3, 5);
    if (n < 0 && errno != EINTR) break;
    if (fds[2].revents & POLLIN) running = false;
    if (fds[0].revents & POLLIN) a.lcm->handle();
    if (fds[1].revents & POLLIN) b.lcm->handle();
    for (Side* s : {&a, &b}) {
      if (s->link->holding() && Clock::now() - s->held_since >= hold) {
        if (auto m = s->link->Flush()) s->other->Publish(*m);
      }
    }
  }
  const nlohmann::json out = {{"in_to_out", CountersJson(a.link->counters())},
                              {"out_to_in", CountersJson(b.link->counters())}};
  std::cout << out.dump() << std::endl;
  return 0;
}

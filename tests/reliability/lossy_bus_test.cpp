// A lossy bus: a lockstep episode whose messages are dropped, duplicated and reordered on the
// way ends with the same outcome and the same ground truth (pe_sim --truth-out, byte for byte)
// as on a clean bus. Two set-ups: the user-space relay pe_relay between the simulator's LCM URL
// and the agents' (always runs), and separate network namespaces ("hosts") joined by veth links
// and a bridge, LCM multicast with ttl=1 (needs root; skipped outside CI when not allowed).

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <optional>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kSeed = "21";

// Where one side of an episode runs: a command prefix (e.g. "ip netns exec NS") and its URL.
struct Host {
  std::vector<std::string> prefix;
  std::string url;
};

struct SplitEpisode {
  int sim_code = -1;
  nlohmann::json result;  // pe_sim's JSON line
  std::string truth;      // the --truth-out file
  std::string sim_err;
  nlohmann::json relay;  // pe_relay's counters (when there was one)
};

std::vector<std::string> Prefixed(const std::vector<std::string>& prefix,
                                  std::vector<std::string> argv) {
  argv.insert(argv.begin(), prefix.begin(), prefix.end());
  return argv;
}

// Agents on `agents`, the simulator on `sim`, and optionally a relay (started first).
SplitEpisode RunSplit(const AgentConfigs& cfg, const Host& sim_host, const Host& agents,
                      const std::optional<std::vector<std::string>>& relay_argv) {
  SplitEpisode e;
  const std::string truth = TempDir() + "/truth.csv";
  std::unique_ptr<Process> relay;
  if (relay_argv) relay = std::make_unique<Process>(*relay_argv);
  Process pursuer(AgentArgv("pursuer", "P1", cfg.pursuer_yaml, agents.url, agents.prefix));
  Process evader(AgentArgv("evader", "E1", cfg.evader_yaml, agents.url, agents.prefix));
  Process sim(Prefixed(sim_host.prefix,
                       {BinPath("pe_sim"), ArenaScenario(), "--mode", "lockstep", "--seed", kSeed,
                        "--lcm-url", sim_host.url, "--truth-out", truth, "--quiet"}));
  const auto code = sim.Wait(240s);
  e.sim_code = code ? *code : sim.Stop();
  e.sim_err = sim.Stderr();
  try {
    e.result = nlohmann::json::parse(sim.LastStdoutLine());
  } catch (const std::exception&) {
    ADD_FAILURE() << "pe_sim printed no JSON line: " << sim.Stdout() << e.sim_err;
  }
  e.truth = launch::ReadTextFile(truth);
  pursuer.Stop(3000ms);
  evader.Stop(3000ms);
  if (relay) {
    relay->Stop(3000ms);
    try {
      e.relay = nlohmann::json::parse(relay->LastStdoutLine());
    } catch (const std::exception&) {
      ADD_FAILURE() << "pe_relay printed no counters: " << relay->Stderr();
    }
  }
  return e;
}

void ExpectSameEpisode(const SplitEpisode& clean, const SplitEpisode& lossy) {
  EXPECT_EQ(clean.sim_code, 0) << clean.sim_err;
  EXPECT_EQ(lossy.sim_code, 0) << lossy.sim_err;
  ASSERT_TRUE(clean.result.is_object() && lossy.result.is_object());
  EXPECT_EQ(clean.result["outcome"], lossy.result["outcome"]);
  EXPECT_EQ(clean.result["ticks"], lossy.result["ticks"]);
  EXPECT_EQ(clean.result["sim_time_s"], lossy.result["sim_time_s"]);
  EXPECT_GT(std::count(clean.truth.begin(), clean.truth.end(), '\n'), 20);
  EXPECT_TRUE(clean.truth == lossy.truth) << "the lossy bus changed the ground truth";
}

const AgentConfigs& Configs() {
  static const AgentConfigs cfg = WriteConfigs(ArenaScenario(), kSeed);
  return cfg;
}

const SplitEpisode& CleanLocalEpisode() {
  static const SplitEpisode clean = [] {
    const std::string url = UniqueLcmUrl();
    return RunSplit(Configs(), {{}, url}, {{}, url}, std::nullopt);
  }();
  return clean;
}

std::vector<std::string> RelayArgv(const std::string& in, const std::string& out, double drop,
                                   double dup, double reorder) {
  return {BinPath("pe_relay"),
          "--in",
          in,
          "--out",
          out,
          "--drop",
          std::to_string(drop),
          "--dup",
          std::to_string(dup),
          "--reorder",
          std::to_string(reorder),
          "--seed",
          "77",
          "--quiet"};
}

TEST(LossyBus, RelayDroppingDuplicatingAndReorderingGivesTheSameEpisode) {
  const std::string sim_url = UniqueLcmUrl();
  const std::string agent_url = UniqueLcmUrl();
  const SplitEpisode lossy = RunSplit(Configs(), {{}, sim_url}, {{}, agent_url},
                                      RelayArgv(sim_url, agent_url, 0.10, 0.05, 0.10));
  ExpectSameEpisode(CleanLocalEpisode(), lossy);
  ASSERT_TRUE(lossy.relay.is_object());
  for (const char* dir : {"in_to_out", "out_to_in"}) {
    EXPECT_GT(lossy.relay[dir]["dropped"].get<long>(), 0) << dir;
    EXPECT_GT(lossy.relay[dir]["duplicated"].get<long>(), 0) << dir;
    EXPECT_GT(lossy.relay[dir]["reordered"].get<long>(), 0) << dir;
  }
  EXPECT_GT(lossy.result["frames_resent"].get<long>(), 0);
}

// --- Network namespaces -------------------------------------------------------------------

int Sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

// Three namespaces: a switch (a bridge without multicast snooping) and two hosts, each joined
// to the bridge by a veth pair, with an address and a multicast route. Removed on destruction.
class NetnsTopology {
 public:
  NetnsTopology() {
    static std::atomic<int> counter{0};
    base_ = "pe" + std::to_string(getpid() % 100000) + "n" + std::to_string(counter++);
    sw_ = base_ + "w";
    sim_ = base_ + "s";
    agents_ = base_ + "a";
  }
  ~NetnsTopology() {
    for (const std::string& ns : {sim_, agents_, sw_}) Sh("ip netns del " + ns);
  }
  // Builds everything; "" on success, else the failing command.
  std::string Build() {
    const std::vector<std::string> steps = {
        "ip netns add " + sw_,
        "ip netns add " + sim_,
        "ip netns add " + agents_,
        "ip -n " + sw_ + " link add br0 type bridge mcast_snooping 0",
        "ip -n " + sw_ + " link set br0 up",
        Leg(sim_, "s", "10.77.0.1"),
        Leg(agents_, "a", "10.77.0.2"),
    };
    for (const std::string& s : steps) {
      // A step may hold several commands joined by ';'.
      if (Sh("set -e; " + s) != 0) return s;
    }
    return "";
  }
  const std::string& sim_ns() const { return sim_; }
  const std::string& agents_ns() const { return agents_; }
  std::string HostIf(const std::string& ns) const {
    return ns == sim_ ? base_ + "s0" : base_ + "a0";
  }
  static std::vector<std::string> Exec(const std::string& ns) {
    return {"ip", "netns", "exec", ns};
  }

 private:
  std::string Leg(const std::string& ns, const std::string& tag, const std::string& ip) const {
    const std::string host_if = base_ + tag + "0", sw_if = base_ + tag + "1";
    return "ip link add " + host_if + " netns " + ns + " type veth peer name " + sw_if + " netns " +
           sw_ + "; ip -n " + sw_ + " link set " + sw_if + " master br0 up; ip -n " + ns +
           " link set lo up; ip -n " + ns + " addr add " + ip + "/24 dev " + host_if + "; ip -n " +
           ns + " link set " + host_if + " up multicast on; ip -n " + ns +
           " route add 224.0.0.0/4 dev " + host_if;
  }
  std::string base_, sw_, sim_, agents_;
};

bool InCi() { return std::getenv("CI") != nullptr; }

TEST(LossyBus, NetworkNamespacesCleanAndLossyLinksGiveTheSameEpisode) {
  NetnsTopology net;
  const std::string failed = getuid() == 0 ? net.Build() : "not root";
  if (!failed.empty()) {
    if (InCi()) FAIL() << "network namespaces are needed in CI: " << failed;
    GTEST_SKIP() << "network namespaces not allowed here (" << failed
                 << "); CI runs this test as root";
  }
  // ttl=1: the multicast crosses the bridge from one "host" to the other.
  const int port = 20000 + static_cast<int>((getpid() * 31) % 40000);
  const std::string bus_url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=1";
  const auto sim_ns = NetnsTopology::Exec(net.sim_ns());
  const auto agents_ns = NetnsTopology::Exec(net.agents_ns());

  const SplitEpisode across =
      RunSplit(Configs(), {sim_ns, bus_url}, {agents_ns, bus_url}, std::nullopt);
  ExpectSameEpisode(CleanLocalEpisode(), across);

  // Lossy links: tc netem on both hosts' links when the kernel has it; else (say so) pe_relay
  // on the simulator's host as a lossy router between its local URL and the bus.
  const std::string netem = " root netem loss 10% duplicate 5% delay 2ms reorder 25% 50%";
  const bool have_netem = Sh("ip netns exec " + net.sim_ns() + " tc qdisc add dev " +
                             net.HostIf(net.sim_ns()) + netem) == 0 &&
                          Sh("ip netns exec " + net.agents_ns() + " tc qdisc add dev " +
                             net.HostIf(net.agents_ns()) + netem) == 0;
  SplitEpisode lossy;
  if (have_netem) {
    lossy = RunSplit(Configs(), {sim_ns, bus_url}, {agents_ns, bus_url}, std::nullopt);
  } else {
    std::cerr << "[ NOTE ] this kernel has no sch_netem: the lossy links are pe_relay on the "
                 "simulator's host, forwarding its local URL to the bus with drop/dup/reorder\n";
    const std::string local_url = "udpm://239.255.76.67:" + std::to_string(port + 1) + "?ttl=0";
    std::vector<std::string> relay = RelayArgv(local_url, bus_url, 0.10, 0.05, 0.10);
    relay.insert(relay.begin(), sim_ns.begin(), sim_ns.end());
    lossy = RunSplit(Configs(), {sim_ns, local_url}, {agents_ns, bus_url}, relay);
    ASSERT_TRUE(lossy.relay.is_object());
    EXPECT_GT(lossy.relay["in_to_out"]["dropped"].get<long>(), 0);
  }
  ExpectSameEpisode(CleanLocalEpisode(), lossy);
  EXPECT_GT(lossy.result["frames_resent"].get<long>(), 0);
  EXPECT_TRUE(LeftBehind(bus_url, 3s).empty()) << Describe(EpisodeProcesses(bus_url));
}

}  // namespace
}  // namespace pe::test

#include "tools/launch/lcm_port.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace pe::launch {
namespace {

constexpr int kLowest = 20000;  // below: ports services often use
constexpr int kHighest = 65535;
constexpr int kMinPorts = 1000;
constexpr int kTries = 200;

}  // namespace

PortRange EphemeralPorts(const std::string& path) {
  std::ifstream in(path);
  PortRange r;
  if (in >> r.lo >> r.hi && r.lo > 0 && r.hi >= r.lo && r.hi <= kHighest) return r;
  return {32768, 60999};
}

PortRange EpisodePorts(const PortRange& ephemeral) {
  const PortRange below{kLowest, std::min(kHighest, ephemeral.lo - 1)};
  const PortRange above{std::max(kLowest, ephemeral.hi + 1), kHighest};
  const PortRange& larger = below.size() >= above.size() ? below : above;
  if (larger.size() < kMinPorts) return {kLowest, kHighest};
  return larger;
}

bool UdpPortFree(int port) {
  // The kernel's socket tables, not a probe bind: a probe holds the port for a moment without
  // SO_REUSEADDR, and an episode of another process binding it just then failed to start.
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      // "  sl: local_address rem_address ...", the local address as HEXADDR:HEXPORT.
      std::istringstream fields(line);
      std::string slot, local;
      if (!(fields >> slot >> local)) continue;
      const std::size_t colon = local.rfind(':');
      if (colon == std::string::npos) continue;
      if (std::strtol(local.c_str() + colon + 1, nullptr, 16) == port) return false;
    }
  }
  return true;
}

std::string FreshLcmUrl() {
  const PortRange range = EpisodePorts(EphemeralPorts());
  // One counter per process, from a random start: parallel episodes of one process never share a
  // port, and two processes rarely start at the same place.
  static std::atomic<std::uint32_t> next{static_cast<std::uint32_t>(std::random_device{}())};
  int port = range.lo;
  for (int i = 0; i < kTries; ++i) {
    port =
        range.lo + static_cast<int>(next.fetch_add(1) % static_cast<std::uint32_t>(range.size()));
    if (UdpPortFree(port)) break;
  }
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

}  // namespace pe::launch

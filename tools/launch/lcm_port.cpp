#include "tools/launch/lcm_port.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <fstream>
#include <random>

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
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;  // cannot tell; the episode reports a failed bind clearly
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool ok = bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  close(fd);
  return ok;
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

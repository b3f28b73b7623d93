#include "tools/launch/lcm_port.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>

namespace pe::launch {
namespace {

constexpr int kLowest = 20000;  // below: ports services often use
constexpr int kHighest = 65535;
constexpr int kMinPorts = 1000;
constexpr int kTries = 200;
// Claims kept at once: far more than the episodes one process runs in parallel, far fewer than
// its file descriptors. Past it the oldest is given up first (its episode holds the port itself
// by then).
constexpr std::size_t kMaxClaims = 64;

struct Claims {
  std::mutex mu;
  std::deque<std::pair<int, int>> held;  // (port, fd), oldest first
};
Claims& TheClaims() {
  static Claims c;
  return c;
}

// Holds UDP `port` with SO_REUSEADDR, as LCM's receive socket binds it, so that the port shows in
// the kernel's tables from the moment it is handed out (another process's FreshLcmUrl then skips
// it) and the episode's own sockets can still bind it. The claim joins no group and receives
// nothing. A claim that cannot be made is not an error: the port is then only as safe as before.
void Claim(int port) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return;
  const int on = 1, off = 0, small = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_ALL, &off, sizeof off);
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return;
  }
  Claims& c = TheClaims();
  const std::lock_guard<std::mutex> lock(c.mu);
  c.held.emplace_back(port, fd);
  while (c.held.size() > kMaxClaims) {
    close(c.held.front().second);
    c.held.pop_front();
  }
}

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
  Claim(port);
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

int UrlPort(const std::string& url) {
  const std::size_t colon = url.rfind(':');
  if (colon == std::string::npos) return -1;
  const char* digits = url.c_str() + colon + 1;
  char* end = nullptr;
  const long port = std::strtol(digits, &end, 10);
  return end == digits || port < 0 || port > kHighest ? -1 : static_cast<int>(port);
}

void ReleaseLcmUrl(const std::string& url) {
  const int port = UrlPort(url);
  Claims& c = TheClaims();
  const std::lock_guard<std::mutex> lock(c.mu);
  for (auto it = c.held.begin(); it != c.held.end(); ++it) {
    if (it->first != port) continue;
    close(it->second);
    c.held.erase(it);
    return;
  }
}

}  // namespace pe::launch

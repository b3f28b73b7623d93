#pragma once
// Ports for the LCM URLs of episodes and of tests that start processes. LCM's receive socket
// binds the URL's port with SO_REUSEADDR, so every process of one episode can share it; but every
// LCM process also holds a send socket on an ephemeral port that the kernel picks, without
// SO_REUSEADDR, and no receive socket can bind a port that such a socket holds ("bind: Address
// already in use": the episode fails at start). So episode ports come from outside the kernel's
// ephemeral range, one process's ports never repeat, and a port some socket holds is skipped.

#include <string>

namespace pe::launch {

struct PortRange {
  int lo = 0;  // inclusive
  int hi = 0;  // inclusive
  int size() const { return hi >= lo ? hi - lo + 1 : 0; }
  bool Contains(int port) const { return port >= lo && port <= hi; }
};

// The kernel's ephemeral port range, read from `path` (Linux: two numbers); Linux's default,
// 32768-60999, when the file is missing or unreadable.
PortRange EphemeralPorts(const std::string& path = "/proc/sys/net/ipv4/ip_local_port_range");

// Ports an episode may use: the larger part of [20000, 65535] outside `ephemeral`; all of
// [20000, 65535] when the ephemeral range leaves less than 1000 ports there.
PortRange EpisodePorts(const PortRange& ephemeral);

// True when no socket of this network namespace holds UDP `port` (IPv4 or IPv6), by the kernel's
// tables in /proc/net; true when they cannot be read.
bool UdpPortFree(int port);

// A fresh LCM URL, udpm://239.255.76.67:PORT?ttl=0: PORT from EpisodePorts(EphemeralPorts()),
// free when chosen, and not handed out before by this process (until the range wraps). The port
// is claimed at once (a socket with SO_REUSEADDR holds it, and the newest 64 claims are kept):
// between the choice and the episode's processes binding it, another process choosing a port saw
// it free, and two tests running side by side once shared one episode's bus.
std::string FreshLcmUrl();

// The port of a udpm URL ("udpm://239.255.76.67:7667?ttl=0": 7667), -1 when it has none.
int UrlPort(const std::string& url);

// Gives up the claim FreshLcmUrl made for `url` (nothing when there is none): once the episode
// is over, so that a process running episode after episode holds no socket for past ones.
void ReleaseLcmUrl(const std::string& url);

}  // namespace pe::launch

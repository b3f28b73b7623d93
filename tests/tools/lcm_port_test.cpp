// Episode ports (tools/launch/lcm_port.hpp): outside the kernel's ephemeral range, where the
// send sockets of every LCM process take theirs, never a port in use, never one handed out
// before by this process.

#include "tools/launch/lcm_port.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>

#include "tests/support/process.hpp"

namespace pe::launch {
namespace {

TEST(LcmPort, TheEphemeralRangeIsReadFromTheKernelFileOrLinuxDefault) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/range") << "40000\t50000\n";
  const PortRange r = EphemeralPorts(dir + "/range");
  EXPECT_EQ(r.lo, 40000);
  EXPECT_EQ(r.hi, 50000);
  const PortRange d = EphemeralPorts(dir + "/missing");
  EXPECT_EQ(d.lo, 32768);
  EXPECT_EQ(d.hi, 60999);
  std::ofstream(dir + "/bad") << "many\n";
  EXPECT_EQ(EphemeralPorts(dir + "/bad").lo, 32768);
}

TEST(LcmPort, EpisodePortsLieOutsideTheEphemeralRange) {
  const PortRange linux_default = EpisodePorts({32768, 60999});
  EXPECT_EQ(linux_default.lo, 20000);
  EXPECT_EQ(linux_default.hi, 32767);
  const PortRange low = EpisodePorts({20000, 40000});
  EXPECT_EQ(low.lo, 40001);
  EXPECT_EQ(low.hi, 65535);
  // Nothing left outside: the whole range, the free-port check alone keeps episodes apart.
  const PortRange all = EpisodePorts({1024, 65535});
  EXPECT_EQ(all.lo, 20000);
  EXPECT_EQ(all.hi, 65535);
}

TEST(LcmPort, APortSomeSocketHoldsIsNotFree) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = 0;  // the kernel picks, as for an LCM send socket
  ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  socklen_t len = sizeof addr;
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const int held = ntohs(addr.sin_port);
  EXPECT_FALSE(UdpPortFree(held)) << held;
  close(fd);
  EXPECT_TRUE(UdpPortFree(held)) << held;
}

TEST(LcmPort, FreshUrlsAreDistinctOutsideTheEphemeralRangeAndFree) {
  const PortRange ephemeral = EphemeralPorts();
  const PortRange allowed = EpisodePorts(ephemeral);
  std::set<int> seen;
  for (int i = 0; i < 500; ++i) {
    const std::string url = FreshLcmUrl();
    ASSERT_EQ(url.rfind("udpm://239.255.76.67:", 0), 0u) << url;
    EXPECT_NE(url.find("?ttl=0"), std::string::npos) << url;
    const int port = UrlPort(url);
    EXPECT_TRUE(allowed.Contains(port)) << port;
    if (allowed.size() < 65536 - 20000) {
      EXPECT_FALSE(ephemeral.Contains(port)) << port;
    }
    EXPECT_TRUE(seen.insert(port).second) << "port " << port << " handed out twice";
  }
}

// From the moment it is handed out, a port shows as held to every other process choosing one,
// while the episode's own LCM sockets (SO_REUSEADDR) still bind it.
TEST(LcmPort, AFreshPortIsClaimedAndStillBindsForLcm) {
  const std::string url = FreshLcmUrl();
  const int port = UrlPort(url);
  EXPECT_FALSE(UdpPortFree(port)) << "port " << port << " looks free to another process";
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  const int on = 1;
  ASSERT_EQ(setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on), 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  EXPECT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0)
      << "an LCM receive socket could not bind the claimed port " << port;
  close(fd);
}

}  // namespace
}  // namespace pe::launch

namespace pe::launch {
namespace {

// A process running episode after episode holds no socket for the past ones.
TEST(LcmPort, UrlPortReadsThePortOfAUrl) {
  EXPECT_EQ(UrlPort("udpm://239.255.76.67:7667?ttl=0"), 7667);
  EXPECT_EQ(UrlPort("udpm://239.255.76.67:21000"), 21000);
  EXPECT_EQ(UrlPort("memq://"), -1);
}

TEST(LcmPort, AReleasedUrlIsNoLongerClaimed) {
  const std::string url = FreshLcmUrl();
  const int port = UrlPort(url);
  ASSERT_FALSE(UdpPortFree(port));
  ReleaseLcmUrl(url);
  EXPECT_TRUE(UdpPortFree(port)) << "port " << port << " still held after its release";
  ReleaseLcmUrl(url);  // twice, or a URL never claimed: nothing happens
  ReleaseLcmUrl("udpm://239.255.76.67:1?ttl=0");
}

}  // namespace
}  // namespace pe::launch

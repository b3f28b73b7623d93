#include "common/agent_seed.hpp"

namespace pe {
namespace {

constexpr std::uint64_t kGamma = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t kMul1 = 0xbf58476d1ce4e5b9ULL;
constexpr std::uint64_t kMul2 = 0x94d049bb133111ebULL;

std::uint64_t SplitMix64(std::uint64_t x) {
  x += kGamma;
  x = (x ^ (x >> 30)) * kMul1;
  x = (x ^ (x >> 27)) * kMul2;
  return x ^ (x >> 31);
}

// The inverse of an odd number modulo 2^64 (Newton's iteration doubles the correct bits).
constexpr std::uint64_t OddInverse(std::uint64_t a) {
  std::uint64_t x = a;  // correct to 3 bits for any odd a
  for (int i = 0; i < 5; ++i) x *= 2 - a * x;
  return x;
}
static_assert(OddInverse(kMul1) * kMul1 == 1 && OddInverse(kMul2) * kMul2 == 1);

// The inverse of y = x ^ (x >> s).
std::uint64_t UnXorShift(std::uint64_t y, int s) {
  std::uint64_t x = y;
  for (int k = s; k < 64; k += s) x ^= y >> k;
  return x;
}

std::uint64_t UnSplitMix64(std::uint64_t z) {
  z = UnXorShift(z, 31) * OddInverse(kMul2);
  z = UnXorShift(z, 27) * OddInverse(kMul1);
  return UnXorShift(z, 30) - kGamma;
}

std::uint64_t IdHash(const std::string& robot_id) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the id
  for (const char ch : robot_id) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
  return SplitMix64(h);
}

}  // namespace

std::uint64_t AgentSeed(std::uint64_t episode_seed, const std::string& robot_id) {
  return SplitMix64(episode_seed ^ IdHash(robot_id));
}

std::uint64_t EpisodeSeedOf(std::uint64_t agent_seed, const std::string& robot_id) {
  return UnSplitMix64(agent_seed) ^ IdHash(robot_id);
}

}  // namespace pe

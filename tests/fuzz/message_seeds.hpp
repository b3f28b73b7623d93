#pragma once
// The seeds of the fuzz targets that read LCM messages, encoded with this build's message
// definitions: file name under tests/fuzz/corpus/ -> bytes. fuzz_make_seeds writes them
// (tools/regen_fuzz_corpus.sh), and FuzzReplay.MessageSeedsAreOfTheCurrentMessages fails when a
// message changed and the committed seeds were not regenerated in the same commit.

#include <map>
#include <pe/motor_command_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <string>

#include "tests/fuzz/fuzz_frame.hpp"

namespace pe::fuzz {

template <typename T>
std::string EncodeSeed(const T& m) {
  std::string b(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

inline std::map<std::string, std::string> MessageSeeds() {
  std::map<std::string, std::string> seeds;
  // Simulator command: good, huge, wrong nonce.
  pe::motor_command_t c;
  c.nonce = 4242;
  c.utime = 50000;
  c.tick = 1;
  c.robot_id = "E1";
  c.left = 0.5;
  c.right = -0.25;
  c.has_seed = true;
  c.seed = static_cast<std::int64_t>(0x8d3f0a2b9c6e4f17ULL);
  seeds["sim_command/good"] = EncodeSeed(c);
  c.left = 1e300;
  seeds["sim_command/huge"] = EncodeSeed(c);
  c.nonce = 1;
  seeds["sim_command/foreign"] = EncodeSeed(c);
  // Agent frame: the next tick after the handshake, and one that sees nothing but walls.
  seeds["agent_frame/tick1"] = EncodeSeed(ValidFrame(1, kFuzzNonce));
  pe::sensor_frame_t f = ValidFrame(2, kFuzzNonce);
  f.ray_hit.assign(180, 1);
  seeds["agent_frame/walls"] = EncodeSeed(f);
  return seeds;
}

}  // namespace pe::fuzz

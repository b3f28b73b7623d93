#pragma once
// One source per fuzz target, built two ways: with PE_LIBFUZZER as a libFuzzer program
// (LLVMFuzzerTestOneInput), and without it as a plain function that the regression test replays
// over the committed corpus (seeds and every crash found), so that a fixed crash stays fixed.

#include <cstddef>
#include <cstdint>

#ifdef PE_LIBFUZZER
#define PE_FUZZ_TARGET(name) \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
#else
#define PE_FUZZ_TARGET(name) int name(const std::uint8_t* data, std::size_t size)
#endif

// A broken invariant: crash loudly so that the fuzzer (or the replay test) sees it.
#define PE_FUZZ_CHECK(cond)        \
  do {                             \
    if (!(cond)) __builtin_trap(); \
  } while (0)

namespace pe::fuzz {
int FuzzMapLoader(const std::uint8_t* data, std::size_t size);
int FuzzScenarioLoader(const std::uint8_t* data, std::size_t size);
int FuzzSimCommand(const std::uint8_t* data, std::size_t size);
int FuzzAgentFrame(const std::uint8_t* data, std::size_t size);
}  // namespace pe::fuzz

// A short soak: pe_soak plays 10 lockstep episodes back to back; none aborts, nothing is left
// behind (processes or descriptors), and the memory of each process kind was sampled.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

TEST(Soak, TenEpisodesBackToBackLeaveNothingBehind) {
  const RunResult r = pe::test::Run(
      {BinPath("pe_soak"), "10", ArenaScenario(), "--first-seed", "100"}, std::chrono::minutes(9));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(launch::LastLine(r.out));
  EXPECT_EQ(j["episodes"], 10);
  EXPECT_EQ(j["failed"], 0) << r.err;
  EXPECT_EQ(j["aborted"], 0) << r.err;
  EXPECT_EQ(j["leaked_processes"], 0) << r.err;
  EXPECT_EQ(j["leaked_fds"], 0) << r.out;
  for (const char* kind : {"pe_sim", "pe_agent"}) {
    EXPECT_GT(j["peak_rss_kb"][kind].get<long>(), 1000) << kind << ": memory was not sampled";
    EXPECT_TRUE(j["rss_growth_pct"][kind].is_number()) << kind;
  }
  // One line per episode before the summary.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 11);
}

}  // namespace
}  // namespace pe::test

// Replays every committed fuzz input (tests/fuzz/corpus/<target>/: the seeds and every crash
// the fuzzers found) through the fuzz targets' own code, in the ordinary build: a crash that was
// fixed stays fixed.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_entry.hpp"
#include "tests/fuzz/message_seeds.hpp"

namespace pe::fuzz {
namespace {

namespace fs = std::filesystem;

std::string ReadCorpusFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int ReplayAll(const std::string& target, int (*fn)(const std::uint8_t*, std::size_t)) {
  int n = 0;
  const fs::path dir = fs::path(PE_SOURCE_DIR) / "tests/fuzz/corpus" / target;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string bytes = ReadCorpusFile(e.path());
    SCOPED_TRACE(e.path().string());
    fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  return n;
}

TEST(FuzzReplay, MapLoader) { EXPECT_GT(ReplayAll("map_loader", FuzzMapLoader), 0); }
TEST(FuzzReplay, ScenarioLoader) { EXPECT_GT(ReplayAll("scenario_loader", FuzzScenarioLoader), 0); }
TEST(FuzzReplay, SimCommand) { EXPECT_GT(ReplayAll("sim_command", FuzzSimCommand), 0); }
TEST(FuzzReplay, AgentFrame) { EXPECT_GT(ReplayAll("agent_frame", FuzzAgentFrame), 0); }

// The message seeds are this build's messages (lcmtypes/README.md, "Version history": the corpus
// is regenerated in the commit that changes a message, with tools/regen_fuzz_corpus.sh). Seeds of
// an old version would only exercise the fingerprint check.
TEST(FuzzReplay, MessageSeedsAreOfTheCurrentMessages) {
  const fs::path corpus = fs::path(PE_SOURCE_DIR) / "tests/fuzz/corpus";
  for (const auto& [name, bytes] : MessageSeeds()) {
    ASSERT_TRUE(fs::exists(corpus / name)) << name << ": run tools/regen_fuzz_corpus.sh";
    EXPECT_TRUE(ReadCorpusFile(corpus / name) == bytes)
        << "tests/fuzz/corpus/" << name
        << " is not what the current messages encode: run tools/regen_fuzz_corpus.sh";
  }
}

// Degenerate inputs every target must take.
TEST(FuzzReplay, EmptyAndTinyInputs) {
  for (auto fn : {FuzzMapLoader, FuzzScenarioLoader, FuzzSimCommand, FuzzAgentFrame}) {
    const std::uint8_t bytes[4] = {0xff, 0x00, 0x7f, 0x80};
    for (std::size_t n = 0; n <= 4; ++n) fn(bytes, n);
  }
}

}  // namespace
}  // namespace pe::fuzz

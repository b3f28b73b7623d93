// The firmware must not know it is simulated, and LCM stays at its edge (docs/DESIGN.md section 2).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/support/process.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> Includes(const fs::path& root) {
  std::vector<std::pair<std::string, std::string>> out;  // (file, included path)
  const std::regex include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".cc") continue;
    std::ifstream in(e.path());
    std::string line;
    std::smatch m;
    while (std::getline(in, line)) {
      if (std::regex_search(line, m, include)) out.emplace_back(e.path().string(), m[1]);
    }
  }
  return out;
}

TEST(Layering, AgentNeverIncludesTheSimulatorAndLcmOnlyInDrivers) {
  const fs::path agent = pe::test::SourcePath("agent");
  const auto includes = Includes(agent);
  ASSERT_GT(includes.size(), 20u);  // the scan found the sources
  for (const auto& [file, inc] : includes) {
    EXPECT_EQ(inc.rfind("simulator/", 0), std::string::npos) << file << " includes " << inc;
    const bool lcm = inc.rfind("lcm/", 0) == 0 || inc.rfind("pe/", 0) == 0;
    const bool in_drivers = file.find("/agent/drivers/") != std::string::npos;
    EXPECT_TRUE(!lcm || in_drivers) << file << " includes " << inc << " outside agent/drivers/";
  }
}

}  // namespace

// cmake -DPE_LCM_JAVA=ON on a machine without liblcm-java: the configure names the missing package
// and succeeds with the option switched off, so that the build folder stays usable (it used to fail
// every later build in that folder).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

std::string CacheEntry(const std::string& build_dir, const std::string& name) {
  std::ifstream in(build_dir + "/CMakeCache.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(name + ":", 0) == 0) return line.substr(line.find('=') + 1);
  }
  return "";
}

TEST(BuildOptions, JavaOptionNamesWhatIsMissingAndLeavesTheBuildFolderUsable) {
  const std::string dir = TempDir() + "/java_build";
  const RunResult first =
      pe::test::Run({PE_CMAKE_COMMAND, "-S", PE_SOURCE_DIR, "-B", dir, "-DPE_LCM_JAVA=ON"}, 300s);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const bool have_jar = std::filesystem::exists("/usr/share/java/lcm.jar");
  if (have_jar) {
    EXPECT_EQ(CacheEntry(dir, "PE_LCM_JAVA"), "ON");
  } else {
    EXPECT_NE(first.err.find("liblcm-java"), std::string::npos) << first.err;
    EXPECT_NE(first.err.find("tools/setup.sh --java"), std::string::npos) << first.err;
    EXPECT_EQ(CacheEntry(dir, "PE_LCM_JAVA"), "OFF");
  }
  // Configuring the same folder again (what every later build does) still works.
  const RunResult again = pe::test::Run({PE_CMAKE_COMMAND, "-S", PE_SOURCE_DIR, "-B", dir}, 300s);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pe::test

// cmake/GitCommit.cmake: the commit every episode's provenance reports is the source tree's at
// build time, not at configure time, and marks a tree with uncommitted changes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/process.hpp"

namespace pe::test {
namespace {

class GitCommitScript : public ::testing::Test {
 protected:
  void SetUp() override {
    repo_ = TempDir();
    out_ = repo_ + "/generated.cpp";
  }
  void Git(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {
        "git", "-C", repo_, "-c", "user.name=t", "-c", "user.email=t@example.com"};
    argv.insert(argv.end(), args.begin(), args.end());
    const RunResult r = pe::test::Run(argv);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string Head() {
    const RunResult r = pe::test::Run({"git", "-C", repo_, "rev-parse", "--short=12", "HEAD"});
    std::string h = r.out;
    while (!h.empty() && (h.back() == '\n' || h.back() == '\r')) h.pop_back();
    return h;
  }
  void Write(const std::string& text) { std::ofstream(repo_ + "/a.txt") << text; }
  std::string Stamp() {
    const RunResult r = pe::test::Run({"cmake", "-DSOURCE_DIR=" + repo_, "-DOUT=" + out_, "-P",
                                       SourcePath("cmake/GitCommit.cmake")});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::string repo_;
  std::string out_;
};

TEST_F(GitCommitScript, ReportsTheCommitAtBuildTimeAndMarksUncommittedChanges) {
  Git({"init", "-q"});
  Write("one\n");
  Git({"add", "a.txt"});
  Git({"commit", "-q", "-m", "one"});
  const std::string first = Head();
  ASSERT_EQ(first.size(), 12u);
  std::string text = Stamp();
  EXPECT_NE(text.find("\"" + first + "\""), std::string::npos) << text;

  // Nothing changed: the file is not rewritten, so nothing that links it rebuilds.
  const auto mtime = std::filesystem::last_write_time(out_);
  std::filesystem::last_write_time(out_, mtime - std::chrono::hours(1));
  const auto backdated = std::filesystem::last_write_time(out_);
  Stamp();
  EXPECT_EQ(std::filesystem::last_write_time(out_), backdated);

  Write("two\n");  // a tracked file edited, not committed
  text = Stamp();
  EXPECT_NE(text.find("\"" + first + "-dirty\""), std::string::npos) << text;

  Git({"commit", "-q", "-am", "two"});  // a new commit, no re-configure
  const std::string second = Head();
  ASSERT_NE(second, first);
  text = Stamp();
  EXPECT_NE(text.find("\"" + second + "\""), std::string::npos) << text;
}

TEST_F(GitCommitScript, OutsideGitTheCommitIsUnknown) {
  const std::string text = Stamp();
  EXPECT_NE(text.find("\"unknown\""), std::string::npos) << text;
}

}  // namespace
}  // namespace pe::test

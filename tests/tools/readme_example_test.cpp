// The README's example picture is what its two commands draw, pixel for pixel. When a behaviour
// change moves the episode, tools/rebaseline.sh redraws it, in a commit whose message starts
// "behaviour change:".

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/support/process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

// The commands as the README shows them (and tools/rebaseline.sh runs them).
constexpr const char* kRunLine =
    "build/bin/pe_run maps/scenarios/arena_0pct.yaml --seed 5 --log episode.lcmlog";
constexpr const char* kViewLine =
    "build/bin/pe_view --log episode.lcmlog --png tools/pe_view/example.png --at 10";

TEST(ReadmeExample, TheReadmeShowsTheCommandsThisTestRuns) {
  std::ifstream in(SourcePath("README.md"));
  std::stringstream readme;
  readme << in.rdbuf();
  EXPECT_NE(readme.str().find(kRunLine), std::string::npos) << kRunLine;
  EXPECT_NE(readme.str().find(kViewLine), std::string::npos) << kViewLine;
}

TEST(ReadmeExample, ThePictureIsWhatItsCommandsDraw) {
  const std::string dir = TempDir();
  const std::string log = dir + "/episode.lcmlog";
  const std::string png = dir + "/example.png";
  const RunResult run =
      pe::test::Run({BinPath("pe_run"), SourcePath("maps/scenarios/arena_0pct.yaml"), "--seed", "5",
                     "--log", log},
                    300s);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const RunResult view =
      pe::test::Run({BinPath("pe_view"), "--log", log, "--png", png, "--at", "10"}, 120s);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const cv::Mat drawn = cv::imread(png, cv::IMREAD_COLOR);
  const cv::Mat shown = cv::imread(SourcePath("tools/pe_view/example.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(drawn.empty()) << png;
  ASSERT_FALSE(shown.empty()) << "tools/pe_view/example.png";
  ASSERT_EQ(drawn.size(), shown.size());
  cv::Mat diff;
  cv::absdiff(drawn, shown, diff);
  cv::Mat any;
  cv::transform(diff, any, cv::Matx13f(1, 1, 1));
  const int differing = cv::countNonZero(any);
  EXPECT_EQ(differing, 0) << differing
                          << " pixels differ from tools/pe_view/example.png (drawn: " << png
                          << "); after a behaviour change, run tools/rebaseline.sh";
}

}  // namespace
}  // namespace pe::test

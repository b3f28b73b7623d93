// Map loading: the ROS map_server YAML with obstacle colours, picture orientation, outline
// pictures, and errors that name the file and field.

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "tests/support/process.hpp"

namespace pe {
namespace {

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kColourYaml =
    "image: pic.png\nresolution: 0.0254\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    "obstacle_colours:\n  - {min_rgb: [0, 0, 0], max_rgb: [100, 100, 100]}\n"
    "  - {min_rgb: [200, 0, 0], max_rgb: [255, 60, 60]}\n";

std::string ErrorOf(const std::string& yaml_path) {
  try {
    LoadMap(yaml_path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MapIo, ColourRangesPictureRowsAndHash) {
  const std::string dir = test::TempDir();
  cv::Mat pic(40, 30, CV_8UC3, cv::Scalar(255, 255, 255));
  pic.at<cv::Vec3b>(0, 0) = cv::Vec3b(0, 0, 0);          // top-left black
  pic.at<cv::Vec3b>(39, 29) = cv::Vec3b(30, 30, 230);    // bottom-right red (BGR)
  pic.at<cv::Vec3b>(20, 10) = cv::Vec3b(150, 150, 150);  // light grey: not in a range
  ASSERT_TRUE(cv::imwrite(dir + "/pic.png", pic));
  const MapData m = LoadMap(Write(dir, "m.yaml", kColourYaml));
  EXPECT_EQ(m.grid.width(), 30);
  EXPECT_EQ(m.grid.height(), 40);
  EXPECT_DOUBLE_EQ(m.grid.resolution_m(), 0.0254);
  EXPECT_EQ(m.grid.At(0, 39), Cell::kOccupied);  // picture row 0 is the grid's top row
  EXPECT_EQ(m.grid.At(29, 0), Cell::kOccupied);
  EXPECT_EQ(m.grid.At(10, 19), Cell::kFree);
  EXPECT_EQ(m.grid.At(5, 5), Cell::kFree);
  EXPECT_EQ(m.image_path, dir + "/pic.png");
  EXPECT_EQ(m.image_sha256.size(), 64u);
  EXPECT_EQ(m.image_sha256, Sha256OfFile(dir + "/pic.png"));
}

TEST(MapIo, Sha256MatchesAKnownDigest) {
  const std::string dir = test::TempDir();
  EXPECT_EQ(Sha256OfFile(Write(dir, "abc.txt", "abc")),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(MapIo, GreyThresholdRuleAndNegate) {
  const std::string dir = test::TempDir();
  cv::Mat pic(10, 10, CV_8UC3, cv::Scalar(255, 255, 255));
  pic.at<cv::Vec3b>(0, 0) = cv::Vec3b(50, 50, 50);     // p = 0.80 > 0.65: obstacle
  pic.at<cv::Vec3b>(0, 5) = cv::Vec3b(120, 120, 120);  // p = 0.53: free
  ASSERT_TRUE(cv::imwrite(dir + "/pic.png", pic));
  const std::string base = "image: pic.png\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n";
  const MapData m = LoadMap(Write(dir, "m.yaml", base + "occupied_thresh: 0.65\nnegate: 0\n"));
  EXPECT_EQ(m.grid.At(0, 9), Cell::kOccupied);
  EXPECT_EQ(m.grid.At(5, 9), Cell::kFree);
  EXPECT_EQ(m.grid.origin(), Vec2(-1.0, 2.0));
  const MapData neg = LoadMap(Write(dir, "n.yaml", base + "occupied_thresh: 0.65\nnegate: 1\n"));
  EXPECT_EQ(neg.grid.At(0, 9), Cell::kFree);
  EXPECT_EQ(neg.grid.At(3, 3), Cell::kOccupied);  // white is an obstacle when negated
}

// Every ray from one side of the drawn line to the other is stopped.
void ExpectLineBlocks(const OccupancyGrid& g, const Vec2& a, const Vec2& b, const char* what) {
  const Vec2 mid = 0.5 * (a + b);
  const Vec2 along = (b - a).normalized();
  const Vec2 n(-along.y(), along.x());
  int leaks = 0;
  for (double s = 0.1; s <= 0.9; s += 0.01) {
    const Vec2 p = a + s * (b - a);
    for (double ang = -1.2; ang <= 1.2; ang += 0.1) {
      const Vec2 dir = (std::cos(ang) * n + std::sin(ang) * along).normalized();
      const Vec2 from = p - 0.5 * dir;
      if (CastRay(g, from, dir, 1.0) > 0.5 + 3 * g.resolution_m()) ++leaks;
    }
  }
  (void)mid;
  EXPECT_EQ(leaks, 0) << what;
}

TEST(MapIo, OutlinePicturesBlockRaysAntiAliasedAndJpeg) {
  const std::string dir = test::TempDir();
  const cv::Point p0(20, 30);
  const cv::Point p1(180, 170);
  const Vec2 a(20.5 * 0.0254, (199 - 30 + 0.5) * 0.0254);
  const Vec2 b(180.5 * 0.0254, (199 - 170 + 0.5) * 0.0254);
  const cv::Point q0(30, 150);
  const cv::Point q1(190, 120);  // shallow: anti-aliasing splits it over two rows
  const Vec2 c(30.5 * 0.0254, (199 - 150 + 0.5) * 0.0254);
  const Vec2 d(190.5 * 0.0254, (199 - 120 + 0.5) * 0.0254);
  for (const std::string ext : {"png", "jpg"}) {
    for (const int line_type : {cv::LINE_8, cv::LINE_AA}) {
      cv::Mat pic(200, 200, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::line(pic, p0, p1, cv::Scalar(0, 0, 0), 1, line_type);
      cv::line(pic, q0, q1, cv::Scalar(0, 0, 0), 1, line_type);
      ASSERT_TRUE(cv::imwrite(dir + "/pic." + ext, pic, {cv::IMWRITE_JPEG_QUALITY, 60}));
      const std::string yaml = std::string(
                                   "resolution: 0.0254\norigin: [0, 0, 0]\n"
                                   "obstacle_colours:\n  - {min_rgb: [0, 0, 0], "
                                   "max_rgb: [160, 160, 160]}\nimage: pic.") +
                               ext + "\n";
      const MapData m = LoadMap(Write(dir, "m.yaml", yaml));
      const std::string what = ext + (line_type == cv::LINE_AA ? " anti-aliased" : " 8-connected");
      ExpectLineBlocks(m.grid, a, b, (what + " diagonal").c_str());
      ExpectLineBlocks(m.grid, c, d, (what + " shallow").c_str());
    }
  }
}

TEST(MapIo, MissingYamlNamesTheFile) {
  EXPECT_NE(ErrorOf("/nonexistent/m.yaml").find("/nonexistent/m.yaml"), std::string::npos);
}

TEST(MapIo, MissingPictureNamesTheImageField) {
  const std::string dir = test::TempDir();
  const std::string e = ErrorOf(Write(dir, "m.yaml", kColourYaml));
  EXPECT_NE(e.find("m.yaml: image"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST(MapIo, UnreadablePictureIsReported) {
  const std::string dir = test::TempDir();
  Write(dir, "pic.png", "this is not a PNG");
  const std::string e = ErrorOf(Write(dir, "m.yaml", kColourYaml));
  EXPECT_NE(e.find("m.yaml: image"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot decode"), std::string::npos) << e;
}

TEST(MapIo, MissingOrWrongTypedFieldsAreNamed) {
  const std::string dir = test::TempDir();
  cv::imwrite(dir + "/pic.png", cv::Mat(5, 5, CV_8UC3, cv::Scalar(255, 255, 255)));
  const auto error_for = [&](const std::string& yaml) {
    return ErrorOf(Write(dir, "m.yaml", yaml));
  };
  EXPECT_NE(error_for("image: pic.png\norigin: [0, 0, 0]\n").find("m.yaml: resolution: missing"),
            std::string::npos);
  EXPECT_NE(error_for("image: pic.png\nresolution: fine\norigin: [0, 0, 0]\n")
                .find("m.yaml: resolution: expected a number"),
            std::string::npos);
  EXPECT_NE(error_for("image: pic.png\nresolution: 0.1\norigin: [0, 0]\n").find("m.yaml: origin"),
            std::string::npos);
  EXPECT_NE(error_for("resolution: 0.1\norigin: [0, 0, 0]\n").find("m.yaml: image: missing"),
            std::string::npos);
  EXPECT_NE(error_for("image: pic.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                      "obstacle_colours:\n  - {min_rgb: [0, 0], max_rgb: [1, 1, 1]}\n")
                .find("m.yaml: obstacle_colours[0].min_rgb"),
            std::string::npos);
  EXPECT_NE(error_for("image: pic.png\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: maybe\n")
                .find("m.yaml: negate"),
            std::string::npos);
}

}  // namespace
}  // namespace pe

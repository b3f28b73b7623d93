// The map picture decoder (libpng, libjpeg) must give what cv::imread gives, the reference the
// rest of the map code was written against, and refuse broken files with a reason.
#include "common/picture_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/process.hpp"

namespace pe {
namespace {

cv::Mat NoisyPicture(int type, std::uint64_t seed) {
  cv::Mat pic(37, 53, type);  // odd sizes catch row-stride mistakes
  cv::RNG rng(seed);
  rng.fill(pic, cv::RNG::UNIFORM, cv::Scalar::all(0),
           cv::Scalar::all(type == CV_16UC3 ? 65536 : 256));
  cv::rectangle(pic, cv::Rect(5, 5, 20, 10), cv::Scalar::all(0), cv::FILLED);
  return pic;
}

cv::Mat Decode(const std::string& path) {
  cv::Mat out;
  std::string why;
  EXPECT_TRUE(ReadPictureBgr(path, &out, &why)) << path << ": " << why;
  return out;
}

std::string WhyNot(const std::string& path) {
  cv::Mat out;
  std::string why;
  EXPECT_FALSE(ReadPictureBgr(path, &out, &why)) << path;
  return why;
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double MaxDifference(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  return cv::norm(a, b, cv::NORM_INF);
}

TEST(PictureIo, LosslessFormatsDecodeExactlyAsOpenCvDoes) {
  const std::string dir = test::TempDir();
  struct Case {
    const char* name;
    int type;
  };
  for (const Case c :
       {Case{"bgr.png", CV_8UC3}, Case{"grey.png", CV_8UC1}, Case{"rgba.png", CV_8UC4},
        Case{"deep.png", CV_16UC3}, Case{"grey.pgm", CV_8UC1}, Case{"colour.ppm", CV_8UC3}}) {
    const std::string path = dir + "/" + c.name;
    ASSERT_TRUE(cv::imwrite(path, NoisyPicture(c.type, 7)));
    const cv::Mat ours = Decode(path);
    const cv::Mat reference = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(reference.empty()) << c.name;
    EXPECT_EQ(MaxDifference(ours, reference), 0.0) << c.name;
  }
}

// Exact with the system libjpeg, the one OpenCV uses: colour and grey, baseline and progressive,
// several qualities (several quantisation tables).
TEST(PictureIo, JpegDecodesExactlyAsOpenCvDoes) {
  const std::string dir = test::TempDir();
  for (const int type : {CV_8UC3, CV_8UC1}) {
    for (const int quality : {50, 80, 95}) {
      for (const int progressive : {0, 1}) {
        const std::string path = dir + "/" + std::to_string(type) + "_" + std::to_string(quality) +
                                 "_" + std::to_string(progressive) + ".jpg";
        ASSERT_TRUE(cv::imwrite(
            path, NoisyPicture(type, 3),
            {cv::IMWRITE_JPEG_QUALITY, quality, cv::IMWRITE_JPEG_PROGRESSIVE, progressive}));
        EXPECT_EQ(MaxDifference(Decode(path), cv::imread(path, cv::IMREAD_COLOR)), 0.0) << path;
      }
    }
  }
}

TEST(PictureIo, TheFormatComesFromTheBytesNotTheName) {
  const std::string dir = test::TempDir();
  ASSERT_TRUE(cv::imwrite(dir + "/real.png", NoisyPicture(CV_8UC3, 1)));
  WriteBytes(dir + "/misnamed.jpg", ReadBytes(dir + "/real.png"));
  EXPECT_EQ(MaxDifference(Decode(dir + "/misnamed.jpg"), Decode(dir + "/real.png")), 0.0);
}

TEST(PictureIo, BrokenFilesAreRefusedWithAReason) {
  const std::string dir = test::TempDir();
  ASSERT_TRUE(cv::imwrite(dir + "/good.png", NoisyPicture(CV_8UC3, 2)));
  ASSERT_TRUE(cv::imwrite(dir + "/good.jpg", NoisyPicture(CV_8UC3, 2)));
  const std::string png = ReadBytes(dir + "/good.png");
  const std::string jpg = ReadBytes(dir + "/good.jpg");
  WriteBytes(dir + "/cut.png", png.substr(0, png.size() / 2));
  WriteBytes(dir + "/cut.jpg", jpg.substr(0, 200));
  WriteBytes(dir + "/text.png", "this is not a picture");
  WriteBytes(dir + "/huge.pgm", "P5 100000 100000 255\n");
  WriteBytes(dir + "/short.ppm", "P6 4 4 255\nabc");

  EXPECT_NE(WhyNot(dir + "/cut.png").find("bad PNG"), std::string::npos);
  EXPECT_NE(WhyNot(dir + "/cut.jpg").find("bad JPEG"), std::string::npos);
  EXPECT_NE(WhyNot(dir + "/text.png").find("not a PNG, JPEG"), std::string::npos);
  EXPECT_NE(WhyNot(dir + "/huge.pgm").find("larger than"), std::string::npos);
  EXPECT_NE(WhyNot(dir + "/short.ppm").find("truncated"), std::string::npos);
  EXPECT_NE(WhyNot(dir + "/absent.png").find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace pe

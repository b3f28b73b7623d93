// PNG decoding against the oracle, cv::imread(path, IMREAD_COLOR), pixel for pixel, over a
// generated corpus: every bit depth and colour type, palette and grey with tRNS, interlaced or
// not, with and without the chunks that ask a decoder for colour correction (gAMA, sRGB, iCCP,
// cHRM). Map pictures from other tools carry them (Stage's autolab.png: gAMA 0.55531), and a
// decoder that applies them turns grey walls into free space.
#include <gtest/gtest.h>
#include <png.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "common/map_io.hpp"
#include "common/picture_io.hpp"
#include "tests/support/process.hpp"

namespace pe {
namespace {

struct Chunks {
  bool gama = false;
  bool srgb = false;
  bool iccp = false;
  bool chrm = false;
};

struct PngSpec {
  int colour_type;
  int bit_depth;
  bool trns = false;
  bool interlaced = false;
  Chunks chunks;
};

// The smallest ICC profile libpng accepts: a 132-byte header (display class, RGB or grey data,
// XYZ connection space, D50 illuminant) and an empty tag table.
std::vector<png_byte> TinyIccProfile(bool grey) {
  std::vector<png_byte> p(132, 0);
  const auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[at + i] = static_cast<png_byte>(v >> (24 - 8 * i));
  };
  const auto put4 = [&](std::size_t at, const char* s) {
    for (int i = 0; i < 4; ++i) p[at + i] = static_cast<png_byte>(s[i]);
  };
  put32(0, 132);
  put32(8, 0x02100000);  // version 2.1
  put4(12, "mntr");
  put4(16, grey ? "GRAY" : "RGB ");
  put4(20, "XYZ ");
  put4(36, "acsp");
  put32(68, 0x0000F6D6);  // D50: X, Y, Z as s15Fixed16
  put32(72, 0x00010000);
  put32(76, 0x0000D32D);
  put32(128, 0);  // no tags
  return p;
}

struct WriteError {
  std::string message;
};

void OnWriteError(png_structp png, png_const_charp message) {
  static_cast<WriteError*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void OnWriteWarning(png_structp png, png_const_charp message) {
  static_cast<WriteError*>(png_get_error_ptr(png))->message = message;
}

// Writes a noisy picture of the given kind (odd size, every sample value likely); returns "" or
// what went wrong.
std::string WritePng(const std::string& path, const PngSpec& spec, std::uint32_t seed) {
  constexpr int kWidth = 29, kHeight = 23;
  const int channels = spec.colour_type == PNG_COLOR_TYPE_GRAY         ? 1
                       : spec.colour_type == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                       : spec.colour_type == PNG_COLOR_TYPE_RGB        ? 3
                       : spec.colour_type == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                                                                       : 1;
  const int max_sample = (1 << spec.bit_depth) - 1;
  std::mt19937 rng(seed);
  std::vector<std::vector<int>> samples(kHeight, std::vector<int>(kWidth * channels));
  for (auto& row : samples) {
    for (int& s : row) s = std::uniform_int_distribution<int>(0, max_sample)(rng);
  }
  // Pack the rows (MSB first below 8 bits, big-endian at 16).
  std::vector<std::vector<png_byte>> rows(kHeight);
  for (int y = 0; y < kHeight; ++y) {
    const std::size_t bits = static_cast<std::size_t>(kWidth) * channels * spec.bit_depth;
    rows[y].assign((bits + 7) / 8, 0);
    std::size_t bit = 0;
    for (const int s : samples[y]) {
      if (spec.bit_depth == 16) {
        rows[y][bit / 8] = static_cast<png_byte>(s >> 8);
        rows[y][bit / 8 + 1] = static_cast<png_byte>(s & 0xff);
      } else if (spec.bit_depth == 8) {
        rows[y][bit / 8] = static_cast<png_byte>(s);
      } else {
        rows[y][bit / 8] |= static_cast<png_byte>(s << (8 - spec.bit_depth - bit % 8));
      }
      bit += spec.bit_depth;
    }
  }
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return "cannot create " + path;
  WriteError err;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, OnWriteError, OnWriteWarning);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return "libpng: " + err.message;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, kWidth, kHeight, spec.bit_depth, spec.colour_type,
               spec.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::array<png_color, 256> palette{};
  std::array<png_byte, 256> alphas{};
  if (spec.colour_type == PNG_COLOR_TYPE_PALETTE) {
    for (int i = 0; i <= max_sample; ++i) {
      palette[i] = {static_cast<png_byte>(rng()), static_cast<png_byte>(rng()),
                    static_cast<png_byte>(rng())};
      alphas[i] = static_cast<png_byte>(i % 3 == 0 ? 0 : 255 - i);
    }
    png_set_PLTE(png, info, palette.data(), max_sample + 1);
    if (spec.trns) png_set_tRNS(png, info, alphas.data(), max_sample + 1, nullptr);
  } else if (spec.trns) {
    png_color_16 key{};
    key.gray = static_cast<png_uint_16>(samples[0][0]);
    key.red = static_cast<png_uint_16>(samples[0][0]);
    key.green = static_cast<png_uint_16>(channels >= 3 ? samples[0][1] : 0);
    key.blue = static_cast<png_uint_16>(channels >= 3 ? samples[0][2] : 0);
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  const bool grey = (spec.colour_type & PNG_COLOR_MASK_COLOR) == 0;
  if (spec.chunks.gama) png_set_gAMA(png, info, 0.55531);  // Stage's autolab.png
  if (spec.chunks.srgb) png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  if (spec.chunks.chrm) {
    png_set_cHRM(png, info, 0.3127, 0.3290, 0.64, 0.33, 0.30, 0.60, 0.15, 0.06);
  }
  const std::vector<png_byte> icc = TinyIccProfile(grey);
  if (spec.chunks.iccp) {
    png_set_iCCP(png, info, "tiny", PNG_COMPRESSION_TYPE_BASE, icc.data(),
                 static_cast<png_uint_32>(icc.size()));
  }
  png_write_info(png, info);
  std::vector<png_bytep> pointers;
  for (auto& r : rows) pointers.push_back(r.data());
  png_write_image(png, pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  return "";
}

bool FileHasChunk(const std::string& path, const char* name) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes.find(name) != std::string::npos;
}

std::string Describe(const PngSpec& s) {
  char text[160];
  std::snprintf(text, sizeof text, "colour type %d, %d bit%s%s%s%s%s%s", s.colour_type, s.bit_depth,
                s.trns ? ", tRNS" : "", s.interlaced ? ", interlaced" : "",
                s.chunks.gama ? ", gAMA" : "", s.chunks.srgb ? ", sRGB" : "",
                s.chunks.iccp ? ", iCCP" : "", s.chunks.chrm ? ", cHRM" : "");
  return text;
}

PngSpec Kind(int colour_type, int bit_depth, bool trns = false) {
  PngSpec s{};
  s.colour_type = colour_type;
  s.bit_depth = bit_depth;
  s.trns = trns;
  return s;
}

std::vector<PngSpec> Corpus() {
  std::vector<PngSpec> kinds;
  for (const int depth : {1, 2, 4, 8, 16}) {
    kinds.push_back(Kind(PNG_COLOR_TYPE_GRAY, depth));
    kinds.push_back(Kind(PNG_COLOR_TYPE_GRAY, depth, true));
    if (depth <= 8) {
      kinds.push_back(Kind(PNG_COLOR_TYPE_PALETTE, depth));
      kinds.push_back(Kind(PNG_COLOR_TYPE_PALETTE, depth, true));
    }
    if (depth >= 8) {
      kinds.push_back(Kind(PNG_COLOR_TYPE_GRAY_ALPHA, depth));
      kinds.push_back(Kind(PNG_COLOR_TYPE_RGB, depth));
      kinds.push_back(Kind(PNG_COLOR_TYPE_RGB, depth, true));
      kinds.push_back(Kind(PNG_COLOR_TYPE_RGB_ALPHA, depth));
    }
  }
  std::vector<PngSpec> corpus;
  const Chunks chunk_sets[] = {{},
                               {true, false, false, false},
                               {false, true, false, false},
                               {false, false, true, false},
                               {true, false, false, true}};
  for (const PngSpec& k : kinds) {
    for (const Chunks& c : chunk_sets) {
      for (const bool interlaced : {false, true}) {
        PngSpec s = k;
        s.chunks = c;
        s.interlaced = interlaced;
        corpus.push_back(s);
      }
    }
  }
  return corpus;
}

TEST(PngCorpus, EveryKindDecodesPixelForPixelAsImreadDoes) {
  const std::string dir = test::TempDir();
  int checked = 0;
  std::uint32_t seed = 1;
  for (const PngSpec& spec : Corpus()) {
    const std::string what = Describe(spec);
    const std::string path = dir + "/corpus.png";
    ASSERT_EQ(WritePng(path, spec, seed++), "") << what;
    if (spec.chunks.gama) {
      EXPECT_TRUE(FileHasChunk(path, "gAMA")) << what;
    }
    if (spec.chunks.srgb) {
      EXPECT_TRUE(FileHasChunk(path, "sRGB")) << what;
    }
    if (spec.chunks.iccp) {
      EXPECT_TRUE(FileHasChunk(path, "iCCP")) << what;
    }
    if (spec.chunks.chrm) {
      EXPECT_TRUE(FileHasChunk(path, "cHRM")) << what;
    }
    const cv::Mat oracle = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(oracle.empty()) << what;
    cv::Mat ours;
    std::string why;
    ASSERT_TRUE(ReadPictureBgr(path, &ours, &why)) << what << ": " << why;
    ASSERT_EQ(ours.size(), oracle.size()) << what;
    ASSERT_EQ(ours.type(), oracle.type()) << what;
    EXPECT_EQ(cv::norm(ours, oracle, cv::NORM_INF), 0.0) << what;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(Corpus().size()));
}

TEST(PngCorpus, TransparentPixelsAreCountedAndKeepTheirStoredColour) {
  const std::string dir = test::TempDir();
  // 16-bit RGBA whose background is transparent white: it stays white (a premultiplying decoder
  // turned it black).
  cv::Mat rgba(8, 8, CV_16UC4, cv::Scalar(65535, 65535, 65535, 0));
  cv::rectangle(rgba, cv::Rect(2, 2, 3, 3), cv::Scalar(0, 0, 0, 65535), cv::FILLED);
  const std::string path = dir + "/transparent.png";
  ASSERT_TRUE(cv::imwrite(path, rgba));
  cv::Mat ours;
  std::string why;
  PictureInfo info;
  ASSERT_TRUE(ReadPictureBgr(path, &ours, &why, &info)) << why;
  EXPECT_EQ(info.transparent_pixels, 64 - 9);
  EXPECT_EQ(ours.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(ours.at<cv::Vec3b>(3, 3), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(cv::norm(ours, cv::imread(path, cv::IMREAD_COLOR), cv::NORM_INF), 0.0);
}

// The case that put robots inside walls: an 8-bit grey picture with a gAMA chunk whose walls are
// grey 85 (p = 0.67 > occupied_thresh 0.65) loads with those walls as obstacles.
TEST(PngCorpus, GreyWallsUnderAGammaChunkAreObstacles) {
  const std::string dir = test::TempDir();
  cv::Mat grey(20, 20, CV_8UC1, cv::Scalar(255));
  cv::rectangle(grey, cv::Rect(5, 5, 10, 10), cv::Scalar(85), cv::FILLED);
  FILE* file = std::fopen((dir + "/walls.png").c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, 20, 20, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_gAMA(png, info, 0.55531);
  png_write_info(png, info);
  for (int y = 0; y < 20; ++y) png_write_row(png, grey.ptr<png_byte>(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  std::ofstream(dir + "/walls.yaml") << "image: walls.png\nresolution: 0.05\n"
                                        "origin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  const MapData map = LoadMap(dir + "/walls.yaml");
  EXPECT_EQ(map.picture_bgr.at<cv::Vec3b>(10, 10), cv::Vec3b(85, 85, 85));
  EXPECT_EQ(map.grid.At(10, 10), Cell::kOccupied);  // inside the square
  EXPECT_EQ(map.grid.At(1, 1), Cell::kFree);
}

}  // namespace
}  // namespace pe

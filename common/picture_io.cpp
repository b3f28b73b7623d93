#include "common/picture_io.hpp"

#include <jpeglib.h>
#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <vector>

namespace pe {
namespace {

using Bytes = std::vector<unsigned char>;

// Bounds a picture's size so that a corrupt header cannot ask for gigabytes.
constexpr long long kMaxPixels = 1LL << 28;

bool TooLarge(long long width, long long height, std::string* why) {
  if (width > 0 && height > 0 && width * height <= kMaxPixels) return false;
  *why = "picture size " + std::to_string(width) + " x " + std::to_string(height) +
         " is empty or larger than " + std::to_string(kMaxPixels) + " pixels";
  return true;
}

bool DecodePng(const Bytes& bytes, cv::Mat* out, std::string* why) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    *why = std::string("bad PNG: ") + image.message;
    return false;
  }
  if (TooLarge(image.width, image.height, why)) {
    png_image_free(&image);
    return false;
  }
  // Read with alpha and drop it ourselves: cv::imread ignores alpha rather than compositing.
  // 16-bit files are read as they are (the simplified API calls them linear and would
  // gamma-encode them otherwise) and keep their high byte, as cv::imread does.
  const bool deep = (image.format & PNG_FORMAT_FLAG_LINEAR) != 0;
  image.format = deep ? PNG_FORMAT_LINEAR_RGB_ALPHA : PNG_FORMAT_BGRA;
  cv::Mat raw(static_cast<int>(image.height), static_cast<int>(image.width),
              deep ? CV_16UC4 : CV_8UC4);
  // The row stride is counted in components, not bytes.
  const auto stride = static_cast<png_int_32>(raw.step[0] / raw.elemSize1());
  if (!png_image_finish_read(&image, nullptr, raw.data, stride, nullptr)) {
    *why = std::string("bad PNG: ") + image.message;
    png_image_free(&image);
    return false;
  }
  cv::Mat bgr(raw.rows, raw.cols, CV_8UC3);
  if (deep) {
    for (int y = 0; y < raw.rows; ++y) {
      for (int x = 0; x < raw.cols; ++x) {
        const cv::Vec4w& rgba = raw.at<cv::Vec4w>(y, x);
        bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(rgba[2] >> 8),
                                            static_cast<unsigned char>(rgba[1] >> 8),
                                            static_cast<unsigned char>(rgba[0] >> 8));
      }
    }
  } else {
    const int from_to[] = {0, 0, 1, 1, 2, 2};
    cv::mixChannels(&raw, 1, &bgr, 1, from_to, 3);
  }
  *out = bgr;
  return true;
}

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void OnJpegError(j_common_ptr info) {
  JpegError* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

void IgnoreJpegMessage(j_common_ptr /*info*/, int /*level*/) {}

// Only plain C objects live across the setjmp, so the longjmp skips no destructor. With
// `pixels` null only the header is read, for the size.
bool DecodeJpegInto(const Bytes& bytes, unsigned char* pixels, int* width, int* height,
                    std::string* why) {
  jpeg_decompress_struct info;
  JpegError err;
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = OnJpegError;
  err.mgr.emit_message = IgnoreJpegMessage;
  if (setjmp(err.jump)) {
    *why = std::string("bad JPEG: ") + err.message;
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = JCS_EXT_BGR;
  if (pixels == nullptr) {
    jpeg_calc_output_dimensions(&info);
    *width = static_cast<int>(info.output_width);
    *height = static_cast<int>(info.output_height);
    jpeg_destroy_decompress(&info);
    return true;
  }
  jpeg_start_decompress(&info);
  if (static_cast<int>(info.output_width) != *width ||
      static_cast<int>(info.output_height) != *height || info.output_components != 3) {
    *why = "bad JPEG: output size changed between header and data";
    jpeg_destroy_decompress(&info);
    return false;
  }
  const std::size_t row = static_cast<std::size_t>(*width) * 3;
  while (info.output_scanline < info.output_height) {
    JSAMPROW rows[1] = {pixels + row * info.output_scanline};
    jpeg_read_scanlines(&info, rows, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

bool DecodeJpeg(const Bytes& bytes, cv::Mat* out, std::string* why) {
  int width = 0;
  int height = 0;
  if (!DecodeJpegInto(bytes, nullptr, &width, &height, why)) return false;
  if (TooLarge(width, height, why)) return false;
  cv::Mat bgr(height, width, CV_8UC3);
  if (!DecodeJpegInto(bytes, bgr.data, &width, &height, why)) return false;
  *out = bgr;
  return true;
}

// Binary netpbm: P5 (grey) and P6 (RGB), maxval up to 65535.
bool DecodePnm(const Bytes& bytes, cv::Mat* out, std::string* why) {
  std::size_t i = 2;
  long long fields[3] = {0, 0, 0};
  for (long long& f : fields) {
    while (i < bytes.size()) {
      if (bytes[i] == '#') {
        while (i < bytes.size() && bytes[i] != '\n') ++i;
      } else if (std::isspace(bytes[i])) {
        ++i;
      } else {
        break;
      }
    }
    if (i >= bytes.size() || !std::isdigit(bytes[i])) {
      *why = "bad PGM/PPM header";
      return false;
    }
    while (i < bytes.size() && std::isdigit(bytes[i]) && f < (1LL << 32)) {
      f = f * 10 + (bytes[i++] - '0');
    }
  }
  const long long width = fields[0];
  const long long height = fields[1];
  const long long maxval = fields[2];
  if (TooLarge(width, height, why)) return false;
  if (maxval < 1 || maxval > 65535) {
    *why = "bad PGM/PPM maximum value " + std::to_string(maxval);
    return false;
  }
  if (i >= bytes.size() || !std::isspace(bytes[i])) {
    *why = "bad PGM/PPM header";
    return false;
  }
  ++i;  // the single whitespace after maxval
  const int channels = bytes[1] == '5' ? 1 : 3;
  const int sample_bytes = maxval > 255 ? 2 : 1;
  const std::size_t need = static_cast<std::size_t>(width * height) * channels * sample_bytes;
  if (bytes.size() - i < need) {
    *why = "PGM/PPM data is truncated";
    return false;
  }
  cv::Mat bgr(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  const unsigned char* p = bytes.data() + i;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      int s[3];
      for (int c = 0; c < channels; ++c) {
        const int v = sample_bytes == 2 ? (p[0] << 8) | p[1] : p[0];
        p += sample_bytes;
        s[c] = static_cast<int>((static_cast<long long>(v) * 255 + maxval / 2) / maxval);
      }
      if (channels == 1) s[1] = s[2] = s[0];
      bgr.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<unsigned char>(s[2]), static_cast<unsigned char>(s[1]),
                    static_cast<unsigned char>(s[0]));
    }
  }
  *out = bgr;
  return true;
}

}  // namespace

bool ReadPictureBgr(const std::string& path, cv::Mat* picture_bgr, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open the file";
    return false;
  }
  const Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto starts_with = [&](std::initializer_list<unsigned char> magic) {
    return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin());
  };
  if (starts_with({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'})) {
    return DecodePng(bytes, picture_bgr, why);
  }
  if (starts_with({0xff, 0xd8, 0xff})) return DecodeJpeg(bytes, picture_bgr, why);
  if (starts_with({'P', '5'}) || starts_with({'P', '6'})) {
    return DecodePnm(bytes, picture_bgr, why);
  }
  *why = "not a PNG, JPEG or binary PGM/PPM picture";
  return false;
}

}  // namespace pe

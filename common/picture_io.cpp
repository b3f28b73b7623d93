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

// libpng's low-level API, with the transforms cv::imread(IMREAD_COLOR) asks for, so that the
// colours are the stored ones: no gamma correction (the simplified API applied the file's gAMA or
// sRGB chunk, which turned grey-85 walls into free space), 16 bits cut to their high byte,
// palette and low-bit grey expanded. Alpha is read, to count transparent pixels, and dropped, not
// composited (the simplified API premultiplied 16-bit pictures, turning a transparent white
// background black).
struct PngInput {
  const Bytes* bytes;
  std::size_t at;
};

struct PngError {
  std::jmp_buf jump;
  char message[200];
};

void OnPngError(png_structp png, png_const_charp message) {
  PngError* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", message);
  std::longjmp(e->jump, 1);
}

void IgnorePngWarning(png_structp /*png*/, png_const_charp /*message*/) {}

void ReadPngBytes(png_structp png, png_bytep data, png_size_t length) {
  PngInput* in = static_cast<PngInput*>(png_get_io_ptr(png));
  if (in->bytes->size() - in->at < length) png_error(png, "file is truncated");
  std::copy_n(in->bytes->data() + in->at, length, data);
  in->at += length;
}

// Only plain C objects and pointers set before the setjmp live across it, so the longjmp skips
// no destructor. `bgra` is allocated by the caller once the size is known (through `size`).
bool DecodePngInto(const Bytes& bytes, cv::Mat* bgra, std::string* why) {
  PngError err{};
  PngInput in{&bytes, 0};
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, OnPngError, IgnorePngWarning);
  if (png == nullptr) {
    *why = "cannot start the PNG decoder";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(err.jump)) {
    *why = std::string("bad PNG: ") + err.message;
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &in, ReadPngBytes);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  if (TooLarge(width, height, why)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int colour_type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((colour_type & PNG_COLOR_MASK_COLOR) == 0) {
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
  }
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_bgr(png);
  png_set_filler(png, 0xff, PNG_FILLER_AFTER);  // no-op when alpha is already there
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(width) * 4) {
    *why = "bad PNG: unexpected row size after expansion";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  bgra->create(static_cast<int>(height), static_cast<int>(width), CV_8UC4);
  // Row by row (every pass of an interlaced picture goes over all rows).
  for (int pass = 0; pass < passes; ++pass) {
    for (png_uint_32 y = 0; y < height; ++y) png_read_row(png, bgra->ptr<png_byte>(y), nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool DecodePng(const Bytes& bytes, cv::Mat* out, PictureInfo* info, std::string* why) {
  cv::Mat bgra;
  if (!DecodePngInto(bytes, &bgra, why)) return false;
  cv::Mat bgr(bgra.rows, bgra.cols, CV_8UC3);
  long long transparent = 0;
  for (int y = 0; y < bgra.rows; ++y) {
    const cv::Vec4b* from = bgra.ptr<cv::Vec4b>(y);
    cv::Vec3b* to = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgra.cols; ++x) {
      to[x] = cv::Vec3b(from[x][0], from[x][1], from[x][2]);
      transparent += from[x][3] != 0xff;
    }
  }
  if (info != nullptr) info->transparent_pixels = transparent;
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

bool ReadPictureBgr(const std::string& path, cv::Mat* picture_bgr, std::string* why,
                    PictureInfo* info) {
  if (info != nullptr) *info = PictureInfo{};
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
    return DecodePng(bytes, picture_bgr, info, why);
  }
  if (starts_with({0xff, 0xd8, 0xff})) return DecodeJpeg(bytes, picture_bgr, why);
  if (starts_with({'P', '5'}) || starts_with({'P', '6'})) {
    return DecodePnm(bytes, picture_bgr, why);
  }
  *why = "not a PNG, JPEG or binary PGM/PPM picture";
  return false;
}

}  // namespace pe

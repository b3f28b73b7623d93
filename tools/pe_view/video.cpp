#include "tools/pe_view/video.hpp"

#include <algorithm>
#include <filesystem>

#include "common/input_error.hpp"

namespace pe::view {

VideoOut::VideoOut(const std::string& path, double fps, cv::Size size) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  int fourcc = 0;
  if (ext == ".avi") {
    fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  } else if (ext == ".mp4") {
    fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  } else {
    throw InputError("--video " + path + ": use a .avi (MJPG) or .mp4 (mp4v) file name");
  }
  if (!writer_.open(path, fourcc, fps, size, true)) {
    throw InputError("--video " + path + ": OpenCV cannot write this file (codec " +
                     (ext == ".avi" ? std::string("MJPG") : std::string("mp4v")) +
                     "); try a .avi name");
  }
}

}  // namespace pe::view

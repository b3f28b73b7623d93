#pragma once
// A video file through OpenCV's VideoWriter: the codec follows the file's extension (.avi:
// MJPG, which Debian's OpenCV always has; .mp4: mp4v through FFmpeg).

#include <opencv2/videoio.hpp>
#include <string>

namespace pe::view {

class VideoOut {
 public:
  // Throws InputError naming the file when the extension is not .avi or .mp4 or the writer
  // cannot be opened.
  VideoOut(const std::string& path, double fps, cv::Size size);
  void Write(const cv::Mat& frame) {
    writer_.write(frame);
    ++frames_;
  }
  int frames() const { return frames_; }

 private:
  cv::VideoWriter writer_;
  int frames_ = 0;
};

}  // namespace pe::view

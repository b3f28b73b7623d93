#pragma once
// Decoding map pictures without OpenCV's imgcodecs. Debian's libopencv-imgcodecs pulls in about
// 120 shared libraries (GDAL, GDCM, poppler, HDF5, ...), and loading them cost pe_sim ~190 ms of
// CPU at every start, a tenth of a whole experiment's time. PNG (libpng) and JPEG (libjpeg-turbo)
// are decoded here, plus binary PGM/PPM, the format of many ROS map_server maps. The format is
// found from the file's first bytes, not its name.

#include <opencv2/core.hpp>
#include <string>

namespace pe {

// What a decoded picture held beyond its colours.
struct PictureInfo {
  long long transparent_pixels = 0;  // alpha below opaque (PNG alpha or tRNS); their colour counts
};

// Decodes a picture file into an 8-bit, 3-channel BGR matrix (row 0 at the top), pixel for pixel
// as cv::imread(path, cv::IMREAD_COLOR) does: the stored colours, with no gamma correction (gAMA,
// sRGB, iCCP and cHRM are ignored), grey and palette expanded, 16-bit samples cut to their high
// byte, alpha dropped (not composited). Returns false and sets *why (the reason, without the file
// name) when the file cannot be read or decoded or its format is not one of the above.
bool ReadPictureBgr(const std::string& path, cv::Mat* picture_bgr, std::string* why,
                    PictureInfo* info = nullptr);

}  // namespace pe

#pragma once
// Decoding map pictures without OpenCV's imgcodecs. Debian's libopencv-imgcodecs pulls in about
// 120 shared libraries (GDAL, GDCM, poppler, HDF5, ...), and loading them cost pe_sim ~190 ms of
// CPU at every start, a tenth of a whole experiment's time. PNG (libpng) and JPEG (libjpeg-turbo)
// are decoded here, plus binary PGM/PPM, the format of many ROS map_server maps. The format is
// found from the file's first bytes, not its name.

#include <opencv2/core.hpp>
#include <string>

namespace pe {

// Decodes a picture file into an 8-bit, 3-channel BGR matrix (row 0 at the top), as
// cv::imread(path, cv::IMREAD_COLOR) would: grey pictures are expanded, alpha is dropped,
// 16-bit samples are scaled to 8 bits. Returns false and sets *why (the reason, without the file
// name) when the file cannot be read or decoded or its format is not one of the above.
bool ReadPictureBgr(const std::string& path, cv::Mat* picture_bgr, std::string* why);

}  // namespace pe

// PNG encoding (libspng) with fixed settings, so the same image gives the same bytes, and atomic
// writing. OpenCV draws; its imgcodecs, which loads some hundred libraries (gdal, gdcm, ...) at
// every tool's start, is not used.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap::plot {

// PNG bytes of a BGR 8-bit image (CV_8UC3), stored as 8-bit RGB; libspng's fixed defaults,
// no time stamp or text.
std::vector<std::uint8_t> EncodePng(const cv::Mat& image);

// EncodePng written atomically to `path` (base/atomic_file.h); kBadInput error when the folder
// is not writable.
Expected<void> WritePng(const cv::Mat& image, const std::string& path);

}  // namespace valvemap::plot

// PNG encoding with fixed settings, so the same image gives the same bytes, and atomic writing.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap::plot {

// PNG bytes of a BGR 8-bit image; zlib level and strategy fixed (kPngCompression), no time stamp.
std::vector<std::uint8_t> EncodePng(const cv::Mat& image);

// EncodePng written atomically to `path` (base/atomic_file.h); kBadInput error when the folder
// is not writable.
Expected<void> WritePng(const cv::Mat& image, const std::string& path);

}  // namespace valvemap::plot

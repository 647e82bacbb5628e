#include "plot/png_file.h"

#include <opencv2/imgcodecs.hpp>
#include <string_view>

#include "base/atomic_file.h"

namespace valvemap::plot {
namespace {

// zlib level 6 (libpng's default, set explicitly so the bytes never depend on OpenCV's default).
constexpr int kPngCompression = 6;

}  // namespace

std::vector<std::uint8_t> EncodePng(const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  const std::vector<int> parameters{cv::IMWRITE_PNG_COMPRESSION, kPngCompression,
                                    cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_DEFAULT};
  VALVEMAP_CHECK(cv::imencode(".png", image, bytes, parameters));
  return bytes;
}

Expected<void> WritePng(const cv::Mat& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  return WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace valvemap::plot

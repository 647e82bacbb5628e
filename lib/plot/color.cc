#include "plot/color.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace valvemap::plot {

Color SeriesColor(int index) {
  static constexpr std::array<Color, 6> kPalette{kBlue, kVermillion, kGreen, kOrange, kSkyBlue, kPurple};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((index % n) + n) % n)];
}

Color ViridisColor(double fraction) {
  // The 256-entry table is built once through OpenCV's own colour map.
  static const cv::Mat kTable = [] {
    cv::Mat gray(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) gray.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    cv::Mat colored;
    cv::applyColorMap(gray, colored, cv::COLORMAP_VIRIDIS);
    return colored;
  }();
  const double clamped = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int index = static_cast<int>(std::lround(clamped * 255.0));
  const cv::Vec3b bgr = kTable.at<cv::Vec3b>(0, index);
  return Color{bgr[2], bgr[1], bgr[0]};
}

}  // namespace valvemap::plot

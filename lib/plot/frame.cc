#include "plot/frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "base/error.h"

namespace valvemap::plot {
namespace {

// Layout [px] and text sizes (Hershey font scale) of every figure.
constexpr int kMarginLeft = 90;
constexpr int kMarginRight = 30;
constexpr int kMarginTop = 45;
constexpr int kMarginBottom = 65;
constexpr int kTickLength = 5;
constexpr double kTickTextScale = 0.45;
constexpr double kLabelTextScale = 0.5;
constexpr double kTitleTextScale = 0.6;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

}  // namespace

PixelPoint Frame::ToPixel(double x_si, double y_si) const {
  return PixelPoint{x_map.ToPixel(x_si * x_axis.unit_per_si), y_map.ToPixel(y_si * y_axis.unit_per_si)};
}

cv::Rect Frame::Box() const { return cv::Rect(box_left, box_top, box_right - box_left + 1, box_bottom - box_top + 1); }

Frame MakeFrame(int width, int height, int right_extra, const Axis& x_axis, PrintedRange x_range, const Axis& y_axis,
                PrintedRange y_range) {
  Frame frame;
  frame.width = width;
  frame.height = height;
  frame.box_left = kMarginLeft;
  frame.box_top = kMarginTop;
  frame.box_right = width - kMarginRight - right_extra;
  frame.box_bottom = height - kMarginBottom;
  VALVEMAP_CHECK(frame.box_right > frame.box_left + 20 && frame.box_bottom > frame.box_top + 20);
  frame.x_axis = x_axis;
  frame.y_axis = y_axis;
  frame.x_map = AxisMap{x_range.lo, x_range.hi, x_axis.scale, static_cast<double>(frame.box_left),
                        static_cast<double>(frame.box_right)};
  frame.y_map = AxisMap{y_range.lo, y_range.hi, y_axis.scale, static_cast<double>(frame.box_bottom),
                        static_cast<double>(frame.box_top)};
  const auto ticks = [](const Axis& axis, PrintedRange range) {
    return axis.scale == AxisScale::kLog ? LogTicks(range.lo, range.hi) : LinearTicks(range.lo, range.hi, kTargetTicks);
  };
  frame.x_ticks = ticks(x_axis, x_range);
  frame.y_ticks = ticks(y_axis, y_range);
  return frame;
}

cv::Mat BlankImage(const Frame& frame) { return cv::Mat(frame.height, frame.width, CV_8UC3, ToScalar(kWhite)); }

cv::Scalar ToScalar(Color color) { return cv::Scalar(color.b, color.g, color.r); }

cv::Point ToShifted(PixelPoint point) {
  constexpr double kScale = 1 << kShift;
  return cv::Point(static_cast<int>(std::lround(point.x * kScale)), static_cast<int>(std::lround(point.y * kScale)));
}

cv::Size TextSize(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline);
}

void DrawText(cv::Mat& image, const std::string& text, cv::Point origin, double scale, Color color) {
  cv::putText(image, text, origin, kFont, scale, ToScalar(color), 1, cv::LINE_AA);
}

void DrawVerticalText(cv::Mat& image, const std::string& text, int left, int center_y, double scale, Color color) {
  const cv::Size size = TextSize(text, scale);
  cv::Mat strip(size.height + 8, size.width + 4, CV_8UC3, ToScalar(kWhite));
  DrawText(strip, text, cv::Point(2, size.height + 3), scale, color);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::clamp(center_y - rotated.rows / 2, 0, std::max(0, image.rows - rotated.rows));
  const cv::Rect target(left, top, std::min(rotated.cols, image.cols - left), std::min(rotated.rows, image.rows - top));
  rotated(cv::Rect(0, 0, target.width, target.height)).copyTo(image(target));
}

void DrawAxes(const Frame& frame, const std::string& title, bool grid, cv::Mat& image) {
  const std::vector<std::string> x_labels = TickLabels(frame.x_ticks, frame.x_axis.scale);
  const std::vector<std::string> y_labels = TickLabels(frame.y_ticks, frame.y_axis.scale);
  for (std::size_t i = 0; i < frame.x_ticks.size(); ++i) {
    const int column = static_cast<int>(std::lround(frame.x_map.ToPixel(frame.x_ticks[i])));
    if (grid) {
      cv::line(image, {column, frame.box_top}, {column, frame.box_bottom}, ToScalar(kGridColor));
    }
    cv::line(image, {column, frame.box_bottom}, {column, frame.box_bottom + kTickLength}, ToScalar(kBlack));
    const cv::Size size = TextSize(x_labels[i], kTickTextScale);
    DrawText(image, x_labels[i], {column - size.width / 2, frame.box_bottom + kTickLength + 4 + size.height},
             kTickTextScale, kBlack);
  }
  int widest_y_label = 0;
  for (std::size_t i = 0; i < frame.y_ticks.size(); ++i) {
    const int row = static_cast<int>(std::lround(frame.y_map.ToPixel(frame.y_ticks[i])));
    if (grid) {
      cv::line(image, {frame.box_left, row}, {frame.box_right, row}, ToScalar(kGridColor));
    }
    cv::line(image, {frame.box_left - kTickLength, row}, {frame.box_left, row}, ToScalar(kBlack));
    const cv::Size size = TextSize(y_labels[i], kTickTextScale);
    widest_y_label = std::max(widest_y_label, size.width);
    DrawText(image, y_labels[i], {frame.box_left - kTickLength - 4 - size.width, row + size.height / 2}, kTickTextScale,
             kBlack);
  }
  cv::rectangle(image, frame.Box(), ToScalar(kBlack));

  const std::string x_label = frame.x_axis.Label();
  const cv::Size x_size = TextSize(x_label, kLabelTextScale);
  DrawText(image, x_label, {(frame.box_left + frame.box_right - x_size.width) / 2, frame.height - 14}, kLabelTextScale,
           kBlack);
  const int y_label_left = std::max(2, frame.box_left - kTickLength - 8 - widest_y_label - 22);
  DrawVerticalText(image, frame.y_axis.Label(), y_label_left, (frame.box_top + frame.box_bottom) / 2, kLabelTextScale,
                   kBlack);
  const cv::Size title_size = TextSize(title, kTitleTextScale);
  DrawText(image, title, {(frame.width - title_size.width) / 2, frame.box_top - 16}, kTitleTextScale, kBlack);
}

void DrawLegend(const Frame& frame, const std::vector<LegendEntry>& entries, LegendPlacement placement,
                const std::vector<Color>& background, cv::Mat& image) {
  if (entries.empty()) return;
  constexpr int kRow = 18;
  constexpr int kSwatch = 24;
  constexpr int kInset = 8;
  int widest = 0;
  for (const LegendEntry& entry : entries) {
    widest = std::max(widest, TextSize(entry.label, kTickTextScale).width);
  }
  const int width = kSwatch + widest + 18;
  const int height = kRow * static_cast<int>(entries.size()) + 8;
  const int left = frame.box_left + kInset;
  const int right = frame.box_right - width - kInset;
  const int top = frame.box_top + kInset;
  const int bottom = frame.box_bottom - height - kInset;
  const std::array<cv::Rect, 4> corners{cv::Rect(right, top, width, height), cv::Rect(left, top, width, height),
                                        cv::Rect(right, bottom, width, height), cv::Rect(left, bottom, width, height)};
  cv::Rect box = corners[0];
  if (placement == LegendPlacement::kAuto) {
    const auto hidden = [&](const cv::Rect& corner) {
      const cv::Rect inside = corner & cv::Rect(0, 0, image.cols, image.rows);
      int count = 0;
      for (int row = inside.y; row < inside.y + inside.height; ++row) {
        for (int column = inside.x; column < inside.x + inside.width; ++column) {
          const cv::Vec3b bgr = image.at<cv::Vec3b>(row, column);
          const Color color{bgr[2], bgr[1], bgr[0]};
          count += std::find(background.begin(), background.end(), color) == background.end();
        }
      }
      return count;
    };
    int fewest = hidden(box);
    for (const cv::Rect& corner : corners) {
      if (const int count = hidden(corner); count < fewest) {
        fewest = count;
        box = corner;
      }
    }
  } else {
    box = corners[static_cast<std::size_t>(placement) - 1];
  }
  cv::rectangle(image, box, ToScalar(kWhite), cv::FILLED);
  cv::rectangle(image, box, ToScalar(kGrey));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const int row = box.y + 4 + kRow * static_cast<int>(i) + kRow / 2;
    const int swatch_left = box.x + 6;
    if (entry.line) {
      cv::line(image, {swatch_left, row}, {swatch_left + kSwatch - 6, row}, ToScalar(entry.color), 2, cv::LINE_AA);
    }
    if (entry.marker) {
      cv::circle(image, {swatch_left + (kSwatch - 6) / 2, row}, 3, ToScalar(entry.color), cv::FILLED, cv::LINE_AA);
    }
    DrawText(image, entry.label, {swatch_left + kSwatch, row + 5}, kTickTextScale, kBlack);
  }
}

}  // namespace valvemap::plot

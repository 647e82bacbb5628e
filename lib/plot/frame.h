// The frame every figure draws in: image size, the plot box, the two axis maps (data -> pixel),
// ticks, title and axis labels. Chart and HeatMap build one; tests use it to find the pixel of a
// data point.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "plot/axis.h"
#include "plot/color.h"

namespace valvemap::plot {

// A point in image pixels (x to the right, y downwards), sub-pixel.
struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

struct Frame {
  int width = 0;  // image size [px]
  int height = 0;
  int box_left = 0;  // plot box [px], inclusive edges
  int box_top = 0;
  int box_right = 0;
  int box_bottom = 0;
  Axis x_axis = {};
  Axis y_axis = {};
  AxisMap x_map;                     // printed units -> pixel column
  AxisMap y_map;                     // printed units -> pixel row (hi at the top)
  std::vector<double> x_ticks = {};  // printed units
  std::vector<double> y_ticks = {};

  // Pixel of the data point (x_si, y_si) given in SI.
  PixelPoint ToPixel(double x_si, double y_si) const;
  // The plot box as an OpenCV rectangle.
  cv::Rect Box() const;
};

// Ticks per axis the frames aim at.
inline constexpr int kTargetTicks = 6;

// Lays out a frame of `width` x `height` pixels with room on the right for `right_extra` pixels
// (a colour bar), axes ranged over the printed ranges given.
Frame MakeFrame(int width, int height, int right_extra, const Axis& x_axis, PrintedRange x_range, const Axis& y_axis,
                PrintedRange y_range);

// A white image of the frame's size.
cv::Mat BlankImage(const Frame& frame);

// Draws the plot box, tick marks, tick labels, grid lines (light grey, when `grid`), axis labels
// and the title.
void DrawAxes(const Frame& frame, const std::string& title, bool grid, cv::Mat& image);

// One legend entry: a swatch (line or filled marker) in `color` and its text.
struct LegendEntry {
  std::string label = {};
  Color color = {};
  bool line = true;
  bool marker = false;
};
// Where the legend goes inside the plot box. kAuto: the corner (top right, top left, bottom
// right, bottom left, first wins a tie) where the box would hide the fewest drawn pixels, a
// drawn pixel being one whose colour is not in `background`.
enum class LegendPlacement { kAuto, kTopRight, kTopLeft, kBottomRight, kBottomLeft };

// Draws a legend box in a corner of the plot box (nothing for no entries).
void DrawLegend(const Frame& frame, const std::vector<LegendEntry>& entries, LegendPlacement placement,
                const std::vector<Color>& background, cv::Mat& image);

// The light grey of grid lines.
inline constexpr Color kGridColor{225, 225, 225};

// Text helpers shared by the figures (Hershey simplex, anti-aliased).
void DrawText(cv::Mat& image, const std::string& text, cv::Point origin, double scale, Color color);
cv::Size TextSize(const std::string& text, double scale);
// Text rotated by 90 degrees counter-clockwise, centred vertically on `center_y`, its left edge
// at column `left`.
void DrawVerticalText(cv::Mat& image, const std::string& text, int left, int center_y, double scale, Color color);

// BGR OpenCV scalar of a colour.
cv::Scalar ToScalar(Color color);

// Sub-pixel drawing precision for cv::line and friends: coordinates are scaled by 2^kShift.
inline constexpr int kShift = 4;
cv::Point ToShifted(PixelPoint point);

}  // namespace valvemap::plot

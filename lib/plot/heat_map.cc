#include "plot/heat_map.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "plot/png_file.h"

namespace valvemap::plot {
namespace {

constexpr int kBarWidth = 18;     // colour bar [px]
constexpr int kBarGap = 16;       // between plot box and bar [px]
constexpr int kHatchSpacing = 6;  // between hatch lines of no-data cells [px]
constexpr double kBarTextScale = 0.45;

void DrawNoDataCell(cv::Mat& image, const cv::Rect& cell) {
  cv::rectangle(image, cell, ToScalar(kNoDataFill), cv::FILLED);
  cv::Mat view = image(cell);
  for (int offset = -cell.height; offset < cell.width; offset += kHatchSpacing) {
    cv::line(view, {offset, cell.height}, {offset + cell.height, 0}, ToScalar(kNoDataHatch), 1);
  }
}

void DrawColorBar(const HeatMap& map, const Frame& frame, cv::Mat& image) {
  const int left = frame.box_right + kBarGap;
  const AxisMap bar{map.color_min, map.color_max, AxisScale::kLinear, static_cast<double>(frame.box_bottom),
                    static_cast<double>(frame.box_top)};
  for (int row = frame.box_top; row <= frame.box_bottom; ++row) {
    const Color color = HeatMapColor(map, bar.FromPixel(row));
    cv::line(image, {left, row}, {left + kBarWidth - 1, row}, ToScalar(color));
  }
  cv::rectangle(image, cv::Rect(left, frame.box_top, kBarWidth, frame.box_bottom - frame.box_top + 1),
                ToScalar(kBlack));
  const std::vector<double> ticks = LinearTicks(map.color_min, map.color_max, kTargetTicks);
  const std::vector<std::string> labels = TickLabels(ticks, AxisScale::kLinear);
  int widest = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const int row = static_cast<int>(std::lround(bar.ToPixel(ticks[i])));
    cv::line(image, {left + kBarWidth, row}, {left + kBarWidth + 4, row}, ToScalar(kBlack));
    const cv::Size size = TextSize(labels[i], kBarTextScale);
    widest = std::max(widest, size.width);
    DrawText(image, labels[i], {left + kBarWidth + 7, row + size.height / 2}, kBarTextScale, kBlack);
  }
  DrawVerticalText(image, map.color_axis.Label(), left + kBarWidth + 12 + widest,
                   (frame.box_top + frame.box_bottom) / 2, kBarTextScale, kBlack);
}

}  // namespace

Frame HeatMapFrame(const HeatMap& map) {
  VALVEMAP_CHECK(map.x_edges.size() >= 2 && map.y_edges.size() >= 2);
  const auto range = [](const Axis& axis, const std::vector<double>& edges) {
    return PrintedRange{axis.min.value_or(edges.front()) * axis.unit_per_si,
                        axis.max.value_or(edges.back()) * axis.unit_per_si};
  };
  return MakeFrame(map.width, map.height, kColorBarColumn, map.x_axis, range(map.x_axis, map.x_edges), map.y_axis,
                   range(map.y_axis, map.y_edges));
}

Color HeatMapColor(const HeatMap& map, double value) {
  return ViridisColor((value - map.color_min) / (map.color_max - map.color_min));
}

cv::Mat RenderHeatMap(const HeatMap& map) {
  const std::size_t nx = map.x_edges.size() - 1;
  const std::size_t ny = map.y_edges.size() - 1;
  VALVEMAP_CHECK(map.values.size() == nx * ny);
  const Frame frame = HeatMapFrame(map);
  cv::Mat image = BlankImage(frame);
  for (std::size_t iy = 0; iy < ny; ++iy) {
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const PixelPoint low = frame.ToPixel(map.x_edges[ix], map.y_edges[iy]);
      const PixelPoint high = frame.ToPixel(map.x_edges[ix + 1], map.y_edges[iy + 1]);
      const int left = static_cast<int>(std::lround(low.x));
      const int right = static_cast<int>(std::lround(high.x));
      const int top = static_cast<int>(std::lround(high.y));
      const int bottom = static_cast<int>(std::lround(low.y));
      const cv::Rect cell = cv::Rect(left, top, right - left, bottom - top) & frame.Box();
      if (cell.area() == 0) continue;
      const double value = map.values[iy * nx + ix];
      if (std::isnan(value)) {
        DrawNoDataCell(image, cell);
      } else {
        cv::rectangle(image, cell, ToScalar(HeatMapColor(map, value)), cv::FILLED);
      }
    }
  }
  DrawAxes(frame, map.title, false, image);

  cv::Mat box = image(frame.Box());
  std::vector<LegendEntry> legend;
  for (const Overlay& overlay : map.overlays) {
    std::vector<cv::Point> points;
    for (const auto& [x, y] : overlay.points) {
      PixelPoint pixel = frame.ToPixel(x, y);
      pixel.x -= frame.box_left;
      pixel.y -= frame.box_top;
      points.push_back(ToShifted(pixel));
    }
    cv::polylines(box, points, overlay.closed, ToScalar(overlay.color), overlay.thickness, cv::LINE_AA, kShift);
    const bool listed =
        std::any_of(legend.begin(), legend.end(), [&](const LegendEntry& e) { return e.label == overlay.label; });
    if (!overlay.label.empty() && !listed) legend.push_back({overlay.label, overlay.color, true, false});
  }
  DrawLegend(frame, legend, map.legend_placement, {kWhite, kNoDataFill, kNoDataHatch}, image);
  DrawColorBar(map, frame, image);
  return image;
}

Expected<void> WriteHeatMapPng(const HeatMap& map, const std::string& path) {
  return WritePng(RenderHeatMap(map), path);
}

}  // namespace valvemap::plot

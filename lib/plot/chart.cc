#include "plot/chart.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "plot/png_file.h"

namespace valvemap::plot {

Frame ChartFrame(const Chart& chart) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (const Series& series : chart.series) {
    VALVEMAP_CHECK(series.x.size() == series.y.size());
    xs.insert(xs.end(), series.x.begin(), series.x.end());
    ys.insert(ys.end(), series.y.begin(), series.y.end());
  }
  return MakeFrame(chart.width, chart.height, 0, chart.x_axis, ChooseRange(chart.x_axis, xs, kTargetTicks),
                   chart.y_axis, ChooseRange(chart.y_axis, ys, kTargetTicks));
}

cv::Mat RenderChart(const Chart& chart) {
  const Frame frame = ChartFrame(chart);
  cv::Mat image = BlankImage(frame);
  DrawAxes(frame, chart.title, chart.grid, image);
  // Series are drawn into the plot box only: the box view clips them.
  cv::Mat box = image(frame.Box());
  const PixelPoint origin{static_cast<double>(frame.box_left), static_cast<double>(frame.box_top)};
  std::vector<LegendEntry> legend;
  for (const Series& series : chart.series) {
    const bool lines = series.style != SeriesStyle::kMarkers;
    const bool markers = series.style != SeriesStyle::kLine;
    const cv::Scalar color = ToScalar(series.color);
    bool have_previous = false;
    cv::Point previous;
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      PixelPoint pixel = frame.ToPixel(series.x[i], series.y[i]);
      if (!std::isfinite(pixel.x) || !std::isfinite(pixel.y)) {
        have_previous = false;
        continue;
      }
      pixel.x -= origin.x;
      pixel.y -= origin.y;
      const cv::Point point = ToShifted(pixel);
      if (lines && have_previous) {
        cv::line(box, previous, point, color, series.line_width, cv::LINE_AA, kShift);
      }
      if (markers) {
        cv::circle(box, point, series.marker_radius << kShift, color, cv::FILLED, cv::LINE_AA, kShift);
      }
      previous = point;
      have_previous = true;
    }
    if (!series.label.empty()) legend.push_back({series.label, series.color, lines, markers});
  }
  if (chart.legend) DrawLegend(frame, legend, chart.legend_placement, {kWhite, kGridColor}, image);
  return image;
}

Expected<void> WriteChartPng(const Chart& chart, const std::string& path) { return WritePng(RenderChart(chart), path); }

}  // namespace valvemap::plot

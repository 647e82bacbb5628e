// Line and scatter charts: series of (x, y) points in SI on linear or log axes, with a legend.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "plot/axis.h"
#include "plot/color.h"
#include "plot/frame.h"

namespace valvemap::plot {

enum class SeriesStyle { kLine, kMarkers, kLineAndMarkers };

struct Series {
  std::string label = {};      // legend text; no legend entry when empty
  std::vector<double> x = {};  // SI, same length as y
  std::vector<double> y = {};  // SI; a non-finite point breaks the line and draws no marker
  Color color = kBlue;
  SeriesStyle style = SeriesStyle::kLine;
  int line_width = 2;     // [px]
  int marker_radius = 3;  // [px]
};

struct Chart {
  std::string title = {};
  Axis x_axis = {};  // name and unit are printed: give both
  Axis y_axis = {};
  std::vector<Series> series = {};  // drawn in order (later on top)
  int width = 800;                  // image size [px]
  int height = 500;
  bool grid = true;
  bool legend = true;
  LegendPlacement legend_placement = LegendPlacement::kAuto;
};

// The frame the chart is drawn in: axis ranges from Axis::min/max or the data of all series.
Frame ChartFrame(const Chart& chart);

// The chart as a BGR image (8 bits per channel). Series x and y of different lengths are a
// programmer error.
cv::Mat RenderChart(const Chart& chart);

// RenderChart as a PNG file (png_file.h: deterministic bytes, atomic write).
Expected<void> WriteChartPng(const Chart& chart, const std::string& path);

}  // namespace valvemap::plot

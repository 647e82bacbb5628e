// Heat maps: a grid of cells coloured by value (viridis) with a colour bar, "no data" cells
// hatched grey, and outlines (polygons, rectangles) drawn over them.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "plot/axis.h"
#include "plot/color.h"
#include "plot/frame.h"

namespace valvemap::plot {

// A polyline or closed polygon over the map, in SI data coordinates.
struct Overlay {
  std::vector<std::array<double, 2>> points = {};  // [x_si, y_si]
  Color color = kWhite;
  int thickness = 2;  // [px]
  bool closed = true;
  std::string label = {};  // legend text; none when empty (one entry per label)
};

struct HeatMap {
  std::string title = {};
  Axis x_axis = {};  // the axes' scales say how the cell edges are spaced
  Axis y_axis = {};
  Axis color_axis = {};              // name and unit of the value ("mean %RSRE", "%")
  std::vector<double> x_edges = {};  // SI, increasing, nx + 1 values
  std::vector<double> y_edges = {};  // SI, increasing, ny + 1 values
  std::vector<double> values = {};   // ny * nx, row-major (values[iy * nx + ix]); NaN = no data
  double color_min = 0.0;            // value at the dark end of the map (colour-axis units)
  double color_max = 1.0;            // value at the bright end; values beyond are clamped
  std::vector<Overlay> overlays = {};
  LegendPlacement legend_placement = LegendPlacement::kAuto;  // the overlays' labels
  int width = 860;                                            // image size [px]
  int height = 560;
};

// Width of the colour bar column right of the plot box [px] (bar, ticks and label).
inline constexpr int kColorBarColumn = 110;
// Fill and hatch of "no data" cells.
inline constexpr Color kNoDataFill{205, 205, 205};
inline constexpr Color kNoDataHatch{150, 150, 150};

// The frame of the heat map: axis ranges are the outer cell edges (or Axis::min/max).
Frame HeatMapFrame(const HeatMap& map);

// The colour a value takes (value in colour-axis units, clamped to [color_min, color_max]).
Color HeatMapColor(const HeatMap& map, double value);

// The map as a BGR image. Edges/values of inconsistent sizes are a programmer error.
cv::Mat RenderHeatMap(const HeatMap& map);

// RenderHeatMap as a PNG file (deterministic bytes, atomic write).
Expected<void> WriteHeatMapPng(const HeatMap& map, const std::string& path);

}  // namespace valvemap::plot

// lib/plot: PNG figures for every stage (drawn with OpenCV core/imgproc, written with libspng). Include this header.
//
// API summary (all data in SI; axes convert to the unit they print):
//   plot::Axis{name, unit, unit_per_si, scale, min, max}   e.g. {"dp", "MPa", 1e-6,
//       AxisScale::kLog}; Label() is "dp [MPa]". min/max (SI) fix the range, else nice ticks
//       around the data.
//   plot::Series{label, x, y, color, style, line_width, marker_radius}
//       style SeriesStyle::kLine | kMarkers | kLineAndMarkers; NaN breaks a line.
//   plot::Chart{title, x_axis, y_axis, series, width, height, grid, legend, legend_placement}
//       legend_placement LegendPlacement::kAuto (the emptiest corner) | kTopRight | ...
//       RenderChart(chart) -> cv::Mat (BGR); WriteChartPng(chart, path) -> Expected<void>;
//       ChartFrame(chart).ToPixel(x_si, y_si) -> the pixel of a data point.
//   plot::HeatMap{title, x_axis, y_axis, color_axis, x_edges, y_edges, values (row-major,
//       NaN = no data, drawn hatched grey), color_min, color_max, overlays, legend_placement,
//       width, height}
//       plot::Overlay{points [[x_si, y_si]...], color, thickness, closed, label}
//       RenderHeatMap / WriteHeatMapPng / HeatMapFrame / HeatMapColor.
//   Colours: plot::Color{r, g, b}; palette kBlue, kVermillion, kGreen, kOrange, kSkyBlue,
//       kPurple, kBlack, kGrey, kWhite; SeriesColor(i) cycles the palette; ViridisColor(f).
//   Ticks: NiceNumber, LinearTicks(lo, hi, n), LogTicks(lo, hi), TickLabels; AxisMap maps
//       printed values to pixels.
//   Files: WritePng(mat, path) / EncodePng(mat): fixed zlib settings, same bytes for the same
//       figure, written atomically.
//
// Example:
//   plot::Chart chart{.title = "Step response", .x_axis = {"time t", "s"},
//                     .y_axis = {"spool x", "mm", 1e3}};
//   chart.series.push_back({.label = "measured", .x = t, .y = x, .color = plot::kBlue});
//   chart.series.push_back({.label = "model", .x = t, .y = x_model, .color = plot::kVermillion});
//   if (auto written = plot::WriteChartPng(chart, "step.png"); !written) {
//     return std::unexpected(written.error());
//   }
#pragma once

#include "plot/axis.h"
#include "plot/chart.h"
#include "plot/color.h"
#include "plot/frame.h"
#include "plot/heat_map.h"
#include "plot/png_file.h"

#include "datasheet/datasheet_figure.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

#include "base/number_text.h"
#include "plot/plot.h"

namespace valvemap::datasheet {
namespace {

constexpr double kLpmPerSi = 60000.0;
constexpr int kPanelWidth = 800, kPanelHeight = 500;

// Markers of a curve's rising and falling steps, against command or spool.
void AddBranches(plot::Chart& chart, const std::vector<CurvePoint>& curve, bool against_spool) {
  for (const int direction : {1, -1}) {
    plot::Series s{.label = direction > 0 ? "rising steps" : "falling steps",
                   .color = direction > 0 ? plot::kBlue : plot::kVermillion,
                   .style = plot::SeriesStyle::kMarkers};
    for (const CurvePoint& p : curve) {
      if (p.direction != direction) continue;
      s.x.push_back(against_spool ? p.spool_m : p.command_V);
      s.y.push_back(p.value);
    }
    chart.series.push_back(std::move(s));
  }
}

// A fitted flow line value = slope (argument - intercept) from its intercept to `end`.
plot::Series LineSeries(const Line& line, double end, const std::string& label) {
  return {.label = label,
          .x = {line.intercept, end},
          .y = {0.0, line.slope * (end - line.intercept)},
          .color = plot::kBlack,
          .style = plot::SeriesStyle::kLine,
          .line_width = 1};
}

}  // namespace

Expected<void> WriteDatasheetFigure(const Datasheet& d, const std::string& path) {
  std::vector<plot::Chart> charts;
  if (d.flow) {
    const FlowFigures& f = *d.flow;
    plot::Chart command{.title = "Flow vs command at " + SixDigits(d.rated_drop_Pa / 1e6) + " MPa valve drop",
                        .x_axis = {"command v", "V"},
                        .y_axis = {"flow q", "L/min", kLpmPerSi}};
    AddBranches(command, f.curve, false);
    command.series.push_back(LineSeries(f.command_line_positive, d.rated_command_V, "flow-gain lines"));
    command.series.push_back(LineSeries(f.command_line_negative, -d.rated_command_V, ""));
    charts.push_back(std::move(command));
    plot::Chart spool{
        .title = "Flow vs spool", .x_axis = {"spool x", "mm", 1e3}, .y_axis = {"flow q", "L/min", kLpmPerSi}};
    AddBranches(spool, f.curve, true);
    double x_max = 0.0, x_min = 0.0;
    for (const CurvePoint& p : f.curve) {
      x_max = std::max(x_max, p.spool_m);
      x_min = std::min(x_min, p.spool_m);
    }
    spool.series.push_back(LineSeries(f.spool_line_positive, x_max, "flow-gain lines"));
    spool.series.push_back(LineSeries(f.spool_line_negative, x_min, ""));
    charts.push_back(std::move(spool));
  }
  if (d.pressure_gain) {
    plot::Chart gain{.title = "Load pressure vs spool, ports blocked",
                     .x_axis = {"spool x", "mm", 1e3},
                     .y_axis = {"load pressure p1 - p2", "MPa", 1e-6}};
    AddBranches(gain, d.pressure_gain->curve, true);
    charts.push_back(std::move(gain));
  }
  if (d.leakage) {
    plot::Chart leakage{.title = "Internal leakage vs command, ports blocked",
                        .x_axis = {"command v", "V"},
                        .y_axis = {"tank return q", "L/min", kLpmPerSi, plot::AxisScale::kLinear, 0.0}};
    AddBranches(leakage, d.leakage->curve, false);
    charts.push_back(std::move(leakage));
  }
  if (charts.empty()) return BadInput(path + ": no curves to draw");
  // Two panels per row; an odd last panel beside a blank one.
  const int rows = static_cast<int>((charts.size() + 1) / 2);
  cv::Mat page(rows * kPanelHeight, 2 * kPanelWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < charts.size(); ++i) {
    charts[i].width = kPanelWidth;
    charts[i].height = kPanelHeight;
    const cv::Mat panel = plot::RenderChart(charts[i]);
    panel.copyTo(page(cv::Rect(static_cast<int>(i % 2) * kPanelWidth, static_cast<int>(i / 2) * kPanelHeight,
                               kPanelWidth, kPanelHeight)));
  }
  return plot::WritePng(page, path);
}

}  // namespace valvemap::datasheet

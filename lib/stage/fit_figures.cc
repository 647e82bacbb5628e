#include "stage/fit_figures.h"

#include <filesystem>
#include <system_error>

#include "base/number_text.h"
#include "plot/plot.h"

namespace valvemap {

Expected<std::vector<std::string>> WriteFitFigures(const std::string& directory, const std::string& prefix,
                                                   const std::vector<ResponseRecord>& records,
                                                   const std::vector<std::vector<double>>& simulated,
                                                   const OutputAxis& axis,
                                                   const std::vector<std::vector<double>>& half_width_95) {
  VALVEMAP_CHECK(records.size() == simulated.size() && half_width_95.size() <= records.size());
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput("cannot create the figure folder " + directory + ": " + error.message());
  std::vector<std::string> paths;
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::vector<double> t(records[r].y.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * records[r].ts_s;
    const std::string stem = std::filesystem::path(records[r].name).stem().string();
    plot::Chart chart;
    chart.title = prefix + ": " + stem + " (measured vs simulated model)";
    chart.x_axis = {"time t", "s"};
    chart.y_axis = {axis.name, axis.unit, axis.unit_per_si};
    chart.series.push_back({.label = "measured", .x = t, .y = records[r].y, .color = plot::kBlue});
    if (r < half_width_95.size() && !half_width_95[r].empty()) {
      VALVEMAP_CHECK(half_width_95[r].size() == simulated[r].size());
      std::vector<double> upper = simulated[r], lower = simulated[r];
      for (std::size_t k = 0; k < upper.size(); ++k) upper[k] += half_width_95[r][k], lower[k] -= half_width_95[r][k];
      chart.series.push_back({.label = "model 95 % band", .x = t, .y = upper, .color = plot::kOrange, .line_width = 1});
      chart.series.push_back({.label = "", .x = t, .y = lower, .color = plot::kOrange, .line_width = 1});
    }
    chart.series.push_back({.label = "model (simulated)", .x = t, .y = simulated[r], .color = plot::kVermillion});
    const std::string path = (std::filesystem::path(directory) / (prefix + "-" + stem + ".png")).string();
    if (Expected<void> written = plot::WriteChartPng(chart, path); !written) return std::unexpected(written.error());
    paths.push_back(path);
  }
  return paths;
}

Expected<std::string> WriteResidualFigure(const std::string& directory, const std::string& prefix,
                                          const ResidualAnalysis& residuals) {
  const auto as_double = [](const std::vector<int>& lags) { return std::vector<double>(lags.begin(), lags.end()); };
  const Correlogram& cross = residuals.cross_correlation;
  const double first = cross.lags.empty() ? 0.0 : cross.lags.front(),
               last = cross.lags.empty() ? 0.0 : cross.lags.back();
  plot::Chart chart;
  chart.title =
      prefix + ": residual analysis (99 % band of white noise, +-" + std::to_string(cross.bound_99).substr(0, 5) + ")";
  chart.x_axis = {"lag", "samples"};
  chart.y_axis = {"correlation coefficient", "1", 1.0};
  chart.legend = true;
  chart.series.push_back({.label = "residual autocorrelation",
                          .x = as_double(residuals.whiteness.lags),
                          .y = residuals.whiteness.values,
                          .color = plot::kBlue,
                          .style = plot::SeriesStyle::kLineAndMarkers});
  chart.series.push_back({.label = "input-residual cross-correlation",
                          .x = as_double(cross.lags),
                          .y = cross.values,
                          .color = plot::kVermillion,
                          .style = plot::SeriesStyle::kLineAndMarkers});
  chart.series.push_back(
      {.label = "99 % band", .x = {first, last}, .y = {cross.bound_99, cross.bound_99}, .color = plot::kGrey});
  chart.series.push_back(
      {.label = "", .x = {first, last}, .y = {-cross.bound_99, -cross.bound_99}, .color = plot::kGrey});
  const std::string path = (std::filesystem::path(directory) / (prefix + "-residuals.png")).string();
  if (Expected<void> written = plot::WriteChartPng(chart, path); !written) return std::unexpected(written.error());
  return path;
}

Expected<void> WriteStepFitFigures(const std::string& directory, const std::string& prefix,
                                   const std::vector<ResponseRecord>& records, const ResponseFit& fit,
                                   const std::vector<ValidationRun>& validation, const OutputAxis& axis) {
  if (directory.empty()) return {};
  std::vector<ResponseRecord> shown = records;
  std::vector<std::vector<double>> curves = fit.simulated;
  for (const ValidationRun& run : validation) {
    shown.push_back(run.record);
    shown.back().name = std::filesystem::path(run.record.name).stem().string() + "-validation";
    curves.push_back(run.simulated);
  }
  Expected<std::vector<std::string>> paths =
      WriteFitFigures(directory, prefix, shown, curves, axis, fit.simulated_half_width_95);
  if (!paths) return std::unexpected(paths.error());
  return {};
}

}  // namespace valvemap

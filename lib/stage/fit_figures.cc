#include "stage/fit_figures.h"

#include <filesystem>
#include <system_error>

#include "plot/plot.h"

namespace valvemap {

Expected<std::vector<std::string>> WriteFitFigures(const std::string& directory, const std::string& prefix,
                                                   const std::vector<ResponseRecord>& records,
                                                   const std::vector<std::vector<double>>& simulated,
                                                   const OutputAxis& axis) {
  VALVEMAP_CHECK(records.size() == simulated.size());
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
    chart.series.push_back({.label = "model (simulated)", .x = t, .y = simulated[r], .color = plot::kVermillion});
    const std::string path = (std::filesystem::path(directory) / (prefix + "-" + stem + ".png")).string();
    if (Expected<void> written = plot::WriteChartPng(chart, path); !written) return std::unexpected(written.error());
    paths.push_back(path);
  }
  return paths;
}

}  // namespace valvemap

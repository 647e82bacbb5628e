#include "orifice/fit_figures.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "orifice/map_uncertainty.h"
#include "plot/plot.h"

namespace valvemap {
namespace {

constexpr int kCurvePoints = 60;                // samples along each fitted curve
constexpr std::size_t kMaxMarkers = 400;        // markers per spool position (subsampled beyond)
constexpr std::size_t kMaxLegendPositions = 8;  // legend entries before labels are left out

std::string PositionLabel(double x_m) {
  char text[64];
  std::snprintf(text, sizeof text, "x = %.3g mm", x_m * 1e3);
  return text;
}

}  // namespace

Expected<std::vector<std::string>> WriteFitFigures(const OrificeFit& fit, const FlowPoints& points,
                                                   const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput(directory + ": cannot create the plot folder (" + error.message() + ")");

  const std::size_t groups = fit.groups.center_m.size();
  std::vector<std::vector<std::size_t>> members(groups);
  for (std::size_t i = 0; i < points.size(); ++i) members[fit.groups.id[i]].push_back(i);
  const bool legend = groups <= kMaxLegendPositions;

  plot::Chart flow{.title = "Valve map: measured and eq 3.8 fit per spool position",
                   .x_axis = {"pressure drop dP", "MPa", 1e-6},
                   .y_axis = {"flow Q", "L/min", 6e4}};
  plot::Chart residuals{.title = "Relative residual of the eq 3.8 fit",
                        .x_axis = {"pressure drop dP", "MPa", 1e-6},
                        .y_axis = {"Q_model / Q_measured - 1", "%", 100.0}};
  for (std::size_t g = 0; g < groups; ++g) {
    const plot::Color color = plot::SeriesColor(static_cast<int>(g));
    const std::size_t stride = std::max<std::size_t>(1, members[g].size() / kMaxMarkers);
    plot::Series measured{.label = legend ? PositionLabel(fit.groups.center_m[g]) + " measured" : "",
                          .color = color,
                          .style = plot::SeriesStyle::kMarkers};
    plot::Series residual{.label = legend ? PositionLabel(fit.groups.center_m[g]) : "",
                          .color = color,
                          .style = plot::SeriesStyle::kMarkers};
    double dp_lo = fit.model.domain.dp_max_Pa, dp_hi = fit.model.domain.dp_min_Pa;
    for (std::size_t k = 0; k < members[g].size(); k += stride) {
      const std::size_t i = members[g][k];
      measured.x.push_back(points.dp_Pa[i]);
      measured.y.push_back(points.q_m3_per_s[i]);
      residual.x.push_back(points.dp_Pa[i]);
      residual.y.push_back(fit.model.Flow(points.x_m[i], points.dp_Pa[i]) / points.q_m3_per_s[i] - 1.0);
    }
    for (std::size_t i : members[g]) {
      dp_lo = std::min(dp_lo, points.dp_Pa[i]);
      dp_hi = std::max(dp_hi, points.dp_Pa[i]);
    }
    plot::Series model{.label = legend ? "eq 3.8 fit" : "", .color = color};
    plot::Series turbulent{.label = legend ? "turbulent orifice" : "", .color = plot::kGrey, .line_width = 1};
    // The 95 % prediction band of a new reading (orifice/map_uncertainty.h), thin lines around the fit.
    plot::Series upper{
        .label = legend && fit.covariance ? "95 % prediction band" : "", .color = color, .line_width = 1};
    plot::Series lower{.color = color, .line_width = 1};
    for (int k = 0; k < kCurvePoints; ++k) {
      const double dp = dp_lo + (dp_hi - dp_lo) * k / (kCurvePoints - 1);
      const double x = fit.groups.center_m[g], q = fit.model.Flow(x, dp);
      model.x.push_back(dp);
      model.y.push_back(q);
      turbulent.x.push_back(dp);
      turbulent.y.push_back(fit.turbulent_model.Flow(x, dp));
      if (fit.covariance) {
        const double half_width = PredictionHalfWidth95(fit.model, *fit.covariance, NewReadingNoise(fit, q), x, dp);
        upper.x.push_back(dp);
        upper.y.push_back(q + half_width);
        lower.x.push_back(dp);
        lower.y.push_back(q - half_width);
      }
    }
    // One legend entry for the shared line styles.
    if (g > 0) model.label = turbulent.label = upper.label = "";
    flow.series.push_back(std::move(turbulent));
    flow.series.push_back(std::move(upper));
    flow.series.push_back(std::move(lower));
    flow.series.push_back(std::move(model));
    flow.series.push_back(std::move(measured));
    residuals.series.push_back(std::move(residual));
  }
  const std::vector<std::string> paths = {(std::filesystem::path(directory) / "fit_flow.png").string(),
                                          (std::filesystem::path(directory) / "fit_residuals.png").string()};
  if (auto written = plot::WriteChartPng(flow, paths[0]); !written) {
    return std::unexpected(written.error());
  }
  if (auto written = plot::WriteChartPng(residuals, paths[1]); !written) {
    return std::unexpected(written.error());
  }
  return paths;
}

}  // namespace valvemap

#include "stage/fit_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "base/error.h"

namespace valvemap {

FitQuality EvaluateFit(std::span<const double> measured, std::span<const double> simulated) {
  VALVEMAP_CHECK(measured.size() == simulated.size() && measured.size() >= 2);
  const std::size_t n = measured.size();
  const double mean = std::accumulate(measured.begin(), measured.end(), 0.0) / static_cast<double>(n);
  std::vector<double> residual(n);
  double error_squares = 0.0;
  double spread_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    residual[i] = measured[i] - simulated[i];
    error_squares += residual[i] * residual[i];
    spread_squares += (measured[i] - mean) * (measured[i] - mean);
  }
  FitQuality quality;
  quality.rms = std::sqrt(error_squares / static_cast<double>(n));
  quality.fit_pct = spread_squares > 0.0 ? 100.0 * (1.0 - std::sqrt(error_squares / spread_squares)) : 0.0;

  const double residual_mean = std::accumulate(residual.begin(), residual.end(), 0.0) / static_cast<double>(n);
  for (double& r : residual) r -= residual_mean;
  const double r0 = std::inner_product(residual.begin(), residual.end(), residual.begin(), 0.0);
  const std::size_t lags = std::min<std::size_t>(kWhitenessLags, n - 1);
  for (std::size_t lag = 1; lag <= lags && r0 > 0.0; ++lag) {
    double sum = 0.0;
    for (std::size_t i = lag; i < n; ++i) sum += residual[i] * residual[i - lag];
    quality.max_autocorrelation = std::max(quality.max_autocorrelation, std::abs(sum / r0));
  }
  quality.residual_white = quality.max_autocorrelation < 2.58 / std::sqrt(static_cast<double>(n));
  return quality;
}

}  // namespace valvemap

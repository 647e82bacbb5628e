#include "signal/velocity_window.h"

#include <cmath>

#include "base/error.h"

namespace valvemap {

double SlopeNoise(double sigma, double period_s, int h) {
  const double n = 2.0 * h + 1.0;
  return sigma * std::sqrt(12.0 / (n * (n * n - 1.0))) / period_s;
}

double SlopeCurvatureBias(double curvature, double period_s, int h) {
  const double hh = static_cast<double>(h);
  return curvature * period_s * period_s * (3.0 * hh * hh + 3.0 * hh - 1.0) / 30.0;
}

double PredictedSlopeError(double sigma, double curvature, double period_s, int h) {
  return std::hypot(SlopeNoise(sigma, period_s, h), SlopeCurvatureBias(curvature, period_s, h));
}

int BestHalfWindow(double sigma, double curvature, double period_s, int max_half_window) {
  VALVEMAP_CHECK(max_half_window >= 1);
  int best = 1;
  double best_error = PredictedSlopeError(sigma, curvature, period_s, 1);
  for (int h = 2; h <= max_half_window; ++h) {
    const double error = PredictedSlopeError(sigma, curvature, period_s, h);
    if (error < best_error) {
      best = h;
      best_error = error;
    }
  }
  return best;
}

}  // namespace valvemap

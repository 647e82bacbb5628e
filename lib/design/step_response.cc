#include "design/step_response.h"

#include <cmath>

#include "base/error.h"
#include "stage/lti_simulation.h"

namespace valvemap {

std::vector<double> StepResponse(const TransferFunction& g, double ts_s, int samples) {
  VALVEMAP_CHECK(samples > 0);
  // SimulateResponse starts at rest at u[0]: a leading zero sample puts the step at k = 1.
  std::vector<double> u(static_cast<std::size_t>(samples) + 1, 1.0);
  u[0] = 0.0;
  std::vector<double> y = SimulateResponse(g, u, ts_s);
  y.erase(y.begin());
  return y;
}

double SettlingTime(const TransferFunction& g, double ts_s, double horizon_s) {
  VALVEMAP_CHECK(ts_s > 0 && horizon_s > ts_s);
  constexpr double kBand = 0.02;  // 2 % criterion
  const double final_value = g.DcGain();
  VALVEMAP_CHECK(std::isfinite(final_value) && final_value != 0.0);
  const int samples = static_cast<int>(std::ceil(horizon_s / ts_s)) + 1;
  const std::vector<double> y = StepResponse(g, ts_s, samples);
  const double band = kBand * std::abs(final_value);
  for (int k = samples - 1; k > 0; --k) {
    const double error = std::abs(y[static_cast<std::size_t>(k - 1)] - final_value);
    if (error > band) {
      // Crossing between samples k-1 (outside) and k (inside).
      const double next = std::abs(y[static_cast<std::size_t>(k)] - final_value);
      const double fraction = (error - band) / (error - next);
      return (k - 1 + fraction) * ts_s;
    }
  }
  return 0.0;
}

}  // namespace valvemap

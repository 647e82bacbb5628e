#include "signal/centred_slope.h"

#include <algorithm>

#include "base/error.h"

namespace valvemap {

std::vector<double> CentredSlope(std::span<const double> values, double period_s, int half_window) {
  VALVEMAP_CHECK(values.size() >= 2 && half_window >= 1 && period_s > 0.0);
  const long n = static_cast<long>(values.size());
  std::vector<double> slope(values.size());
  for (long k = 0; k < n; ++k) {
    const long h = std::max(1L, std::min({static_cast<long>(half_window), k, n - 1 - k}));
    const long lo = std::max(0L, k - h), hi = std::min(n - 1, k + h);
    // Least-squares slope over [lo, hi] with abscissae j - k (centred when the window is).
    double mean_j = 0.0, mean_y = 0.0;
    for (long j = lo; j <= hi; ++j) {
      mean_j += static_cast<double>(j - k);
      mean_y += values[static_cast<std::size_t>(j)];
    }
    const double count = static_cast<double>(hi - lo + 1);
    mean_j /= count;
    mean_y /= count;
    double sxy = 0.0, sxx = 0.0;
    for (long j = lo; j <= hi; ++j) {
      const double dj = static_cast<double>(j - k) - mean_j;
      sxy += dj * (values[static_cast<std::size_t>(j)] - mean_y);
      sxx += dj * dj;
    }
    slope[static_cast<std::size_t>(k)] = sxy / sxx / period_s;
  }
  return slope;
}

}  // namespace valvemap

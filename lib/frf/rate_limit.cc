#include "frf/rate_limit.h"

#include <algorithm>
#include <cmath>

#include "signal/centred_slope.h"

namespace valvemap {

RateLimitCheck CheckRateLimit(const std::vector<std::span<const double>>& outputs, double ts_s) {
  const int half_window = std::max(1, static_cast<int>(std::lround(0.5 * kRateWindow_s / ts_s)));
  std::vector<double> rates;
  for (const std::span<const double> y : outputs) {
    for (const double rate : CentredSlope(y, ts_s, half_window)) rates.push_back(std::abs(rate));
  }
  RateLimitCheck check;
  if (rates.empty()) return check;
  std::vector<double> sorted = rates;
  const auto quantile = static_cast<std::size_t>(kPeakQuantile * static_cast<double>(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(quantile), sorted.end());
  check.peak_rate = sorted[quantile];
  const auto near =
      std::count_if(rates.begin(), rates.end(), [&](double r) { return r >= kNearPeak * check.peak_rate; });
  check.fraction_at_peak = static_cast<double>(near) / static_cast<double>(rates.size());
  check.rate_limited = check.peak_rate > 0.0 && check.fraction_at_peak >= kRateLimitedFraction;
  return check;
}

}  // namespace valvemap

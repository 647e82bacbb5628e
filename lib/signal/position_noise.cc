#include "signal/position_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace valvemap {
namespace {

constexpr double kMadToSigma = 1.4826;             // sigma of a normal law / its median absolute value
constexpr double kClipSigmas = 5.0;                // d2 beyond this many robust deviations are motion
constexpr double kSecondDifferenceVariance = 6.0;  // var(d2) / sigma^2 for white noise

}  // namespace

double EstimatePositionNoise(std::span<const double> position) {
  if (position.size() < 3) return 0.0;
  std::vector<double> d2(position.size() - 2);
  for (std::size_t k = 1; k + 1 < position.size(); ++k) {
    d2[k - 1] = std::abs(position[k + 1] - 2.0 * position[k] + position[k - 1]);
  }
  std::vector<double> sorted = d2;
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  const double clip = *middle > 0.0 ? kClipSigmas * kMadToSigma * *middle : std::numeric_limits<double>::infinity();
  double sum_squares = 0.0;
  std::size_t kept = 0;
  for (const double d : d2) {
    if (d > clip) continue;
    sum_squares += d * d;
    ++kept;
  }
  return std::sqrt(sum_squares / static_cast<double>(kept) / kSecondDifferenceVariance);
}

}  // namespace valvemap

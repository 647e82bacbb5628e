#include "signal/velocity_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "base/error.h"
#include "base/number_text.h"
#include "signal/centred_slope.h"
#include "signal/position_noise.h"
#include "signal/velocity_window.h"

namespace valvemap {
namespace {

constexpr double kCandidateStep = 1.25;  // candidate half windows grow by this factor
constexpr double kMmPerM = 1e3;

std::string Number(double v) {
  std::ostringstream text;
  text.precision(4);
  text << v;
  return text.str();
}

std::unexpected<VelocityError> Fail(VelocityError::Kind kind, std::size_t sample, std::string message) {
  return std::unexpected(VelocityError{kind, sample, std::move(message)});
}

// The kCurvatureQuantile quantile of |v''| [m/s^3] of `velocity` from second differences at lag
// 2 h (windows that barely overlap, so the estimate's own noise stays small).
double CurvatureQuantile(const std::vector<double>& velocity, double period_s, int h) {
  const std::size_t lag = 2 * static_cast<std::size_t>(h);
  if (velocity.size() <= 2 * lag) return 0.0;
  const double span_s = static_cast<double>(lag) * period_s;
  const double scale = 1.0 / (span_s * span_s);
  std::vector<double> curvature;
  curvature.reserve(velocity.size() - 2 * lag);
  for (std::size_t k = lag; k + lag < velocity.size(); ++k) {
    curvature.push_back(std::abs(velocity[k + lag] - 2.0 * velocity[k] + velocity[k - lag]) * scale);
  }
  const auto rank =
      curvature.begin() + static_cast<std::ptrdiff_t>(kCurvatureQuantile * static_cast<double>(curvature.size() - 1));
  std::nth_element(curvature.begin(), rank, curvature.end());
  return *rank;
}

}  // namespace

Expected<void> VelocityOptions::Validate() const {
  if (window_s && !(std::isfinite(*window_s) && *window_s > 0.0)) {
    return UsageError("velocity window: expected a positive length in s, got " + SixDigits(*window_s));
  }
  return {};
}

std::expected<VelocityEstimate, VelocityError> EstimateVelocity(std::span<const double> time_s,
                                                                std::span<const double> position_m,
                                                                const VelocityOptions& options) {
  VALVEMAP_CHECK(time_s.size() == position_m.size());
  if (Expected<void> valid = options.Validate(); !valid)
    return Fail(VelocityError::Kind::kBadOptions, 0, valid.error().message);
  const std::size_t n = time_s.size();
  for (std::size_t k = 1; k < n; ++k) {
    if (!(time_s[k] > time_s[k - 1])) {
      return Fail(
          VelocityError::Kind::kTimeNotIncreasing, k,
          "expected increasing time, got t = " + Number(time_s[k]) + " s after t = " + Number(time_s[k - 1]) + " s");
    }
  }
  // The automatic window is at most half the record, so at least 1 + 4 h samples for h = 1.
  const std::size_t min_automatic = 5;
  if (!options.window_s && n < min_automatic) {
    return Fail(VelocityError::Kind::kTooFewSamples, 0,
                "expected at least " + std::to_string(min_automatic) + " samples for a velocity window, got " +
                    std::to_string(n));
  }
  VelocityEstimate estimate;
  estimate.period_s = n >= 2 ? (time_s[n - 1] - time_s[0]) / static_cast<double>(n - 1) : 0.0;
  if (options.window_s) {
    const double samples = estimate.period_s > 0.0 ? *options.window_s / estimate.period_s : 0.0;
    estimate.half_window = std::max(1, static_cast<int>(std::lround((samples - 1.0) / 2.0)));
    estimate.automatic = false;
    const auto needed = static_cast<std::size_t>(estimate.window_samples());
    if (n < needed) {
      return Fail(VelocityError::Kind::kTooFewSamples, 0,
                  "expected at least " + std::to_string(needed) + " samples for a " + Number(*options.window_s) +
                      " s velocity window, got " + std::to_string(n));
    }
  }

  estimate.position_noise_m = EstimatePositionNoise(position_m);
  const auto [lowest, highest] = std::minmax_element(position_m.begin(), position_m.end());
  const double span_m = *highest - *lowest;
  if (span_m <= kNoMotionSigmas * estimate.position_noise_m) {
    return Fail(VelocityError::Kind::kNoMotion, 0,
                "expected the position to move, it spans " + Number(span_m * kMmPerM) + " mm, within " +
                    Number(kNoMotionSigmas) + " x its noise " + Number(estimate.position_noise_m * kMmPerM) + " mm");
  }

  const double dt = estimate.period_s;
  const double sigma = estimate.position_noise_m;
  if (estimate.automatic) {
    // Each candidate window is scored with the curvature seen at its own scale; the best score
    // wins. Too short a window sees noise as curvature (a large score); a window longer than the
    // motion's features sees them (the bias term).
    const int max_half_window = static_cast<int>((n - 1) / 4);
    double best_error = std::numeric_limits<double>::infinity();
    for (int h = 1; h <= max_half_window; h = std::max(h + 1, static_cast<int>(std::lround(h * kCandidateStep)))) {
      const double curvature = CurvatureQuantile(CentredSlope(position_m, dt, h), dt, h);
      const double error = PredictedSlopeError(sigma, curvature, dt, h);
      if (error < best_error) {
        best_error = error;
        estimate.half_window = h;
        estimate.curvature_m_per_s3 = curvature;
      }
    }
  }
  estimate.velocity_m_per_s = CentredSlope(position_m, dt, estimate.half_window);
  if (!estimate.automatic) {
    estimate.curvature_m_per_s3 = CurvatureQuantile(estimate.velocity_m_per_s, dt, estimate.half_window);
  }
  estimate.velocity_noise_m_per_s = SlopeNoise(sigma, dt, estimate.half_window);
  estimate.velocity_bias_m_per_s = SlopeCurvatureBias(estimate.curvature_m_per_s3, dt, estimate.half_window);
  return estimate;
}

}  // namespace valvemap

// Velocity of a sampled position (a cylinder LVDT) by a centred least-squares slope
// (signal/centred_slope.h) whose window is chosen from the data: the position noise from second
// differences (signal/position_noise.h), the velocity's curvature from the data itself, and the
// window that minimises the predicted error (signal/velocity_window.h). The window is centred,
// so it adds no lag. Sampling is taken as regular at the mean period.
//
// The window is chosen among candidate half windows h = 1, 2, 3, 4, 5, 6, 8, 10, ... (x1.25) up
// to a quarter of the record: each is scored by its predicted error with the curvature |v''|
// measured at its own scale (the 90th percentile over the record of the second difference of
// its velocity at a lag of two half windows, / (2 h dt)^2), and the least score wins. The
// percentile makes the window fit 90 % of the record, so a few sharp features (the starts and
// stops of held operating points) set the window once they are a tenth of the record, and the
// stops and reversals themselves are dropped downstream (signal/motion_margins.h). Too short a
// window reads its noise as curvature and scores high; too long a one sees the real curvature.
#pragma once

#include <cstddef>
#include <expected>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct VelocityOptions {
  std::optional<double> window_s;  // a fixed window length [s] (N dt), else chosen from the data

  // kUsage error naming the bad field.
  Expected<void> Validate() const;
};

struct VelocityEstimate {
  std::vector<double> velocity_m_per_s;  // one per sample
  double period_s = 0.0;                 // mean sample period
  int half_window = 0;                   // h: the window is N = 2 h + 1 samples
  bool automatic = true;                 // chosen from the data (not --velocity-window-s)
  double position_noise_m = 0.0;         // sigma, estimated from the data
  double curvature_m_per_s3 = 0.0;       // |v''| of the bias term (measured at a fixed window too)
  double velocity_noise_m_per_s = 0.0;   // e_n: the noise the window leaves in the velocity
  double velocity_bias_m_per_s = 0.0;    // e_b: the predicted curvature bias
  double lag_s = 0.0;                    // 0: a centred window

  int window_samples() const { return 2 * half_window + 1; }
  double window_s() const { return window_samples() * period_s; }
};

// Why a record has no velocity. `sample` is the offending sample (kTimeNotIncreasing) or 0.
struct VelocityError {
  enum class Kind { kTimeNotIncreasing, kNoMotion, kTooFewSamples, kBadOptions };
  Kind kind = Kind::kTooFewSamples;
  std::size_t sample = 0;
  std::string message;  // "expected ...": the caller adds where
};

// The quantile of |v''| the window must suit.
inline constexpr double kCurvatureQuantile = 0.9;

// A position that spans no more than this many noise sigmas has not moved: pure noise of a
// record of 10^5 samples spans about 9 sigma.
inline constexpr double kNoMotionSigmas = 10.0;

// The velocity [m/s] of `position_m` sampled at `time_s` (same size). Errors, exact texts:
//   kTimeNotIncreasing  "expected increasing time, got t = 1.2 s after t = 1.3 s"
//   kNoMotion           "expected the position to move, it spans 0.012 mm, within 10 x its
//                        noise 0.0031 mm"
//   kTooFewSamples      "expected at least 25 samples for a 0.48 s velocity window, got 12"
//                       (the automatic window needs 5: a window of 3 is at most half the record)
std::expected<VelocityEstimate, VelocityError> EstimateVelocity(std::span<const double> time_s,
                                                                std::span<const double> position_m,
                                                                const VelocityOptions& options);

}  // namespace valvemap

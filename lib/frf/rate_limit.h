// Whether the output was rate-limited (slew-rate saturation: a valve whose spool speed is capped
// by its pilot stage's saturated drive answers a large sinusoid with a triangle). Linear
// frequency-response figures do not describe such a record: the amplitude ratio falls as 1/f
// from where the demanded rate exceeds the cap, at any order of the underlying dynamics.
// Test: the output's rate (centred slope over kRateWindow_s, signal/centred_slope.h) is
// compared with its peak (the kPeakQuantile quantile of |rate|, robust to single noisy
// samples); a linear response to a sweep reaches its peak rate only near one frequency, for a
// small part of the record, while a rate-limited one sits at the cap through every cycle of
// the saturated band. Rate-limited when at least kRateLimitedFraction of the samples are
// within kNearPeak of the peak.
#pragma once

#include <span>
#include <vector>

namespace valvemap {

inline constexpr double kRateWindow_s = 0.01;
inline constexpr double kPeakQuantile = 0.999;
inline constexpr double kNearPeak = 0.95;
inline constexpr double kRateLimitedFraction = 0.05;

struct RateLimitCheck {
  double peak_rate = 0.0;         // output unit per second
  double fraction_at_peak = 0.0;  // of all samples, |rate| >= kNearPeak peak
  bool rate_limited = false;
};

// Over every output; `ts_s` the common sample period. Precondition: each output has >= 2
// samples.
RateLimitCheck CheckRateLimit(const std::vector<std::span<const double>>& outputs, double ts_s);

}  // namespace valvemap

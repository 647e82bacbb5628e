// Transmission delay between two uniformly sampled signals by cross-correlation, to a fraction
// of a sample (thesis Sec. 3.3.2: the flow measured at the cylinder lags the flow the valve map
// predicts at the valve; the delay is removed before the two are compared).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct DelayEstimate {
  double delay_s = 0.0;          // > 0: `delayed` lags `reference` by this much
  double lag_samples = 0.0;      // the same in sample periods (sub-sample)
  double correlation = 0.0;      // normalised cross-correlation at the peak lag, [-1, 1]
  bool at_search_limit = false;  // the peak is at +-max_delay_s: the true delay may be larger
};

// The sample period [s] of time stamps `t_s` (strictly increasing): the mean step. kBadInput
// error "<source>: expected uniform sampling for delay estimation (steps from A s to B s)" when
// a step differs from the mean by more than 1 % (a resampled or gapped log), or with fewer than
// two samples.
Expected<double> UniformSamplePeriod(std::span<const double> t_s, const std::string& source);

// Delay of `delayed` relative to `reference` (same length n, sampled every sample_period_s):
// the lag k in [-K, K] samples, K = round(max_delay_s / sample_period_s), maximising the
// correlation coefficient r(k) of the mean-removed signals over their overlap at lag k
// (computed with an FFT, Eigen's kissfft), refined to a fraction of a sample by the vertex of
// a least-squares parabola through r over the lags around the peak where r is within 0.05 of
// its peak (r(k-1), r(k), r(k+1) for a sharp peak, more for a slow signal's flat one).
// kBadInput error when n < 4 K + 4 (too short for the search), K < 1, or either signal is
// constant (nothing to correlate). Sizes that differ are a programmer error.
Expected<DelayEstimate> EstimateDelay(std::span<const double> reference, std::span<const double> delayed,
                                      double sample_period_s, double max_delay_s);

// `values` advanced by `lag_samples` (>= 0 or < 0, fractional): result[i] = values(i + lag) by
// linear interpolation between samples; NaN where i + lag falls outside [0, n - 1]. Advancing a
// delayed signal by its estimated lag aligns it with the reference.
std::vector<double> AdvanceBySamples(std::span<const double> values, double lag_samples);

}  // namespace valvemap

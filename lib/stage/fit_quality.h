// How well a simulated model response matches a measured one.
//
// Fit % = 100 (1 - ||y - y_sim|| / ||y - mean(y)||) (normalised root-mean-square error) on the
// SIMULATED response: the model runs from the input alone over the whole record, it is never
// reset to measured outputs (this is not a one-step-ahead prediction fit). 100 % is perfect,
// 0 % is no better than the mean, negative is worse.
#pragma once

#include <span>

namespace valvemap {

struct FitQuality {
  double fit_pct = 0.0;              // 100 (1 - NRMSE) [%]
  double rms = 0.0;                  // sqrt(mean((y - y_sim)^2)), unit of y
  double max_autocorrelation = 0.0;  // max |r_k| of the residual, lags 1..kWhitenessLags
  bool residual_white = false;       // every |r_k| < 2.58 / sqrt(N) (99 % band for white noise)
};

inline constexpr int kWhitenessLags = 20;

// Quality of `simulated` against `measured` (same size, >= 2 samples; programmer error otherwise).
// A flat measurement (zero variance) has fit_pct = 0 by convention.
FitQuality EvaluateFit(std::span<const double> measured, std::span<const double> simulated);

}  // namespace valvemap

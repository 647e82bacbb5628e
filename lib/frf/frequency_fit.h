// A continuous-time process model with dead time (stage/process_model.h: p1d, p2ud, ... as
// `sysid fit --model` names them) fitted to an H1 estimate by weighted complex least squares:
//   min over p of  sum_k |G(j w_k; p) e^{-j w_k Td} - H_k|^2 / sigma_k^2,   sigma_k = eps_k |H_k|
// over the reliable points only, eps_k the normalised random error of |H| (welch_estimate.h,
// floored at kMinRandomError so that a coherence of 1 does not take all the weight). Ceres
// (trust region, central-difference Jacobians of the stage's own model evaluation) from several
// starts scaled to the estimate's crossing frequencies; the lowest cost wins. The output offset
// has no frequency response and is held at 0.
// Fit % in the frequency domain, as MATLAB's tfest on frequency data reports it:
//   100 (1 - ||H - G|| / ||H - mean(H)||) over the reliable points (complex, unweighted).
#pragma once

#include <string>

#include "base/error.h"
#include "base/summary.h"
#include "frf/welch_estimate.h"
#include "stage/process_model.h"

namespace valvemap {

inline constexpr double kMinRandomError = 1e-3;

struct FrequencyFit {
  ProcessModel model;  // offset 0
  double fit_pct = 0.0;
  double cost = 0.0;  // half the weighted sum of squares at the solution
  // Ceres' outcome for the winning start (signal/ceres_summary.h); costs as `cost`.
  Summary summary;
};

struct FrequencyFitOptions {
  int max_iterations = 200;  // Ceres trust-region iterations per start

  // kUsage error naming the option.
  Expected<void> Validate() const;
};

// kBadInput when fewer reliable points than twice the free parameters (each point gives two
// residuals, but a fit needs some to spare).
Expected<FrequencyFit> FitFrequencyResponse(const FrequencyResponseEstimate& estimate, const ProcessModelSpec& spec,
                                            const FrequencyFitOptions& options = {});

}  // namespace valvemap

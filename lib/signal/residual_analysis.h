// Residual analysis of a fitted model, as MATLAB's `resid` does it: the residuals'
// autocorrelation (whiteness: a model that leaves structure in them can be improved) and the
// input-residual cross-correlation (independence: a model that misses a path from the input
// leaves the input in them), each against its 99 % band of white noise, +-2.58 / sqrt(N).
//   r_ee(k) = sum_t e(t) e(t + k) / sum_t e(t)^2,                         k = 1..max_lag
//   r_ue(k) = sum_t u(t) e(t + k) / sqrt(sum u^2 sum e^2) (u, e mean-removed), k = -max_lag..max_lag
// Several records are pooled as `ResidualVarianceInflation` pools them (each record's own lags,
// sums added), so no lag crosses from one record into the next.
#pragma once

#include <span>
#include <vector>

namespace valvemap {

struct Correlogram {
  std::vector<int> lags;          // samples
  std::vector<double> values;     // correlation coefficient at each lag, in [-1, 1]
  double bound_99 = 0.0;          // 2.58 / sqrt(N)
  std::vector<int> failing_lags;  // lags where |value| > bound_99
};

struct ResidualAnalysis {
  Correlogram whiteness;          // r_ee, lags 1..max_lag
  Correlogram cross_correlation;  // r_ue, lags -max_lag..max_lag (positive: input leads)
  double samples = 0.0;           // N over every record
};

// `residuals[i]` and `inputs[i]` are record i's residuals (measured - model) and input, equal
// lengths. max_lag 25 as MATLAB's default; lags beyond a record's length add nothing.
ResidualAnalysis AnalyseResiduals(const std::vector<std::span<const double>>& residuals,
                                  const std::vector<std::span<const double>>& inputs, int max_lag = 25);

}  // namespace valvemap

// Accuracy of a flow map on a set of points: the numbers every fit report compares models by.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "orifice/spool_groups.h"

namespace valvemap {

// %RSRE of one estimate, eq 3.15: 100 sqrt((measured - estimated)^2 / measured^2).
// Precondition measured != 0.
inline double RootSquaredRelativeError_pct(double measured, double estimated) {
  return 100.0 * std::abs((measured - estimated) / measured);
}

struct FlowMetrics {
  double rmse_m3_per_s = 0.0;  // sqrt(mean (Q - Qhat)^2)
  double mean_rsre_pct = 0.0;  // mean of eq 3.15 over the points
  double max_rsre_pct = 0.0;
  double r_squared = 0.0;                       // 1 - SS_res / SS_tot (absolute flows)
  std::vector<double> per_spool_mean_rsre_pct;  // mean %RSRE per spool group
};

// Metrics of `predicted` against `measured` (same length, measured != 0), grouped by `groups`.
FlowMetrics ComputeFlowMetrics(std::span<const double> measured, std::span<const double> predicted,
                               const SpoolGroups& groups);

}  // namespace valvemap

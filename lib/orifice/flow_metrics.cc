#include "orifice/flow_metrics.h"

#include <algorithm>

#include "base/error.h"

namespace valvemap {

FlowMetrics ComputeFlowMetrics(std::span<const double> measured, std::span<const double> predicted,
                               const SpoolGroups& groups) {
  VALVEMAP_CHECK(measured.size() == predicted.size() && groups.id.size() == measured.size() && !measured.empty());
  FlowMetrics m;
  const double n = static_cast<double>(measured.size());
  double mean_q = 0.0;
  for (double q : measured) mean_q += q;
  mean_q /= n;
  double ss_res = 0.0, ss_tot = 0.0, sum_rsre = 0.0;
  m.per_spool_mean_rsre_pct.assign(groups.center_m.size(), 0.0);
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const double e = measured[i] - predicted[i];
    ss_res += e * e;
    ss_tot += (measured[i] - mean_q) * (measured[i] - mean_q);
    const double rsre = RootSquaredRelativeError_pct(measured[i], predicted[i]);
    sum_rsre += rsre;
    m.max_rsre_pct = std::max(m.max_rsre_pct, rsre);
    m.per_spool_mean_rsre_pct[groups.id[i]] += rsre;
  }
  for (std::size_t g = 0; g < groups.center_m.size(); ++g) {
    m.per_spool_mean_rsre_pct[g] /= static_cast<double>(groups.size[g]);
  }
  m.rmse_m3_per_s = std::sqrt(ss_res / n);
  m.mean_rsre_pct = sum_rsre / n;
  m.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : 0.0;
  return m;
}

}  // namespace valvemap

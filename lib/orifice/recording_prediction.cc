#include "orifice/recording_prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orifice/flow_metrics.h"

namespace valvemap {

Expected<RecordingPrediction> PredictRecording(const ModifiedOrifice& model, const Recording& recording) {
  const auto x = recording.Values(Role::kSpool);
  const auto dp = recording.Values(Role::kPressureDrop);
  const auto q = recording.Values(Role::kFlow);
  if (x.empty() || dp.empty()) {
    return BadInput(recording.source + ": expected columns for roles x and dp (or p1 and p2)");
  }
  RecordingPrediction p;
  p.q_model_m3_per_s.assign(x.size(), 0.0);
  if (!q.empty()) p.rsre_pct.assign(x.size(), std::numeric_limits<double>::quiet_NaN());
  std::size_t counted = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool on_branch = model.branch == OrificeBranch::kMirrored
                               ? x[i] != 0.0
                               : (model.branch == OrificeBranch::kPositive ? x[i] > 0.0 : x[i] < 0.0);
    if (!on_branch || !(dp[i] > 0.0)) {
      ++p.off_branch;
      continue;
    }
    const double opening = std::abs(x[i]);
    if (!model.domain.Contains(opening, dp[i])) ++p.outside_domain;
    p.q_model_m3_per_s[i] = model.Flow(opening, dp[i]);
    if (!q.empty() && q[i] != 0.0) {
      const double rsre = RootSquaredRelativeError_pct(std::abs(q[i]), p.q_model_m3_per_s[i]);
      p.rsre_pct[i] = rsre;
      p.mean_rsre_pct += rsre;
      p.max_rsre_pct = std::max(p.max_rsre_pct, rsre);
      ++counted;
    }
  }
  if (counted > 0) p.mean_rsre_pct /= static_cast<double>(counted);
  return p;
}

}  // namespace valvemap

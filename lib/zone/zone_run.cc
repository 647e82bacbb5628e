#include "zone/zone_run.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "orifice/recording_prediction.h"
#include "signal/steady_window.h"

namespace valvemap {

Expected<ZoneRun> MakeZoneRun(const Recording& recording, const ModifiedOrifice& model) {
  const auto x = recording.Values(Role::kSpool);
  const auto dp = recording.Values(Role::kPressureDrop);
  const auto q = recording.Values(Role::kFlow);
  const auto t = recording.Values(Role::kTime);
  if (x.empty() || dp.empty() || q.empty()) {
    return BadInput(recording.source + ": expected columns for roles x, dp (or p1 and p2) and q");
  }
  // The model's flow on its branch, and eq 3.15 where it applies (orifice/recording_prediction.h).
  Expected<RecordingPrediction> prediction = PredictRecording(model, recording);
  if (!prediction) return std::unexpected(prediction.error());
  ZoneRun run;
  run.source = recording.source;
  run.t_s.assign(t.begin(), t.end());
  const std::size_t n = x.size();
  run.x_m.assign(n, 0.0);
  run.dp_Pa.assign(n, 0.0);
  run.q_measured_m3_per_s.assign(n, 0.0);
  run.q_estimated_m3_per_s.assign(n, 0.0);
  run.usable.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(prediction->rsre_pct[i])) {
      ++run.unusable;
      continue;
    }
    run.usable[i] = true;
    run.x_m[i] = std::abs(x[i]);
    run.dp_Pa[i] = dp[i];
    run.q_measured_m3_per_s[i] = std::abs(q[i]);
    run.q_estimated_m3_per_s[i] = prediction->q_model_m3_per_s[i];
  }
  if (run.unusable == n) {
    return BadInput(recording.source +
                    ": no usable sample (x on the model's branch, dP > 0, "
                    "Q != 0)");
  }
  if (run.t_s.empty()) return run;  // no time: a static run, nothing to track dynamically
  const std::vector<bool> held = HeldSpoolSamples(t, x, dp, q, SteadyWindowOptions{});
  const auto held_count = static_cast<std::size_t>(std::count(held.begin(), held.end(), true));
  run.dynamic = static_cast<double>(held_count) < kStaticWindowCoverage * static_cast<double>(n);
  if (run.dynamic) return run;
  for (std::size_t i = 0; i < n; ++i) {
    if (run.usable[i] && !held[i]) {
      run.usable[i] = false;
      ++run.not_held;
    }
  }
  return run;
}

}  // namespace valvemap

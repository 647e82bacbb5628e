#include "zone/zone_run.h"

#include <cmath>

#include "orifice/recording_prediction.h"
#include "signal/steady_window.h"

namespace valvemap {
namespace {

// A pressure-drop tolerance no recording exceeds [Pa] (1 TPa).
constexpr double kAnyPressureDrop = 1e12;

bool IsStatic(const ZoneRun& run) {
  if (run.t_s.empty()) return true;  // no time: nothing to track dynamically
  // Only the spool has to be held: the thesis's static tests hold x while the load pressure
  // varies (Sec. 3.3.1, "fixed spool displacement and variable pressure"), so the pressure
  // tolerance is opened wide.
  SteadyWindowOptions held_spool;
  held_spool.dp_tolerance_Pa = kAnyPressureDrop;
  held_spool.settle_fraction = 0.0;
  const std::vector<SteadyWindow> windows =
      FindSteadyWindows(run.t_s, run.x_m, run.dp_Pa, run.q_measured_m3_per_s, held_spool);
  std::size_t covered = 0;
  for (const SteadyWindow& window : windows) covered += window.end - window.begin;
  return static_cast<double>(covered) >= kStaticWindowCoverage * static_cast<double>(run.size());
}

}  // namespace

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
    return BadInput(recording.source + ": no usable sample (x on the model's branch, dP > 0, "
                    "Q != 0)");
  }
  run.dynamic = !IsStatic(run);
  return run;
}

}  // namespace valvemap

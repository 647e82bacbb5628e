// The constant-velocity matrix of Sec. 5.5 on a valve whose flow law drifts during the run
// (valvesim lffc --drift; thesis future work 3): the cases run back to back as one session on
// the session's clock, the valve's flow gain ramping by `drift.change` over `drift.ramp_s` from
// the session's start (sim/flow_gain_drift.h), twice on the same noise streams:
//  - fixed: the controller's maps as exported (what the thesis's controller would do);
//  - adapted: the online map update (online_map_adaptation.h) running beside the controller,
//    its maps carried from case to case as on a machine that keeps running.
// Each case is scored as lffc_run.h scores it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "base/error.h"
#include "export/map_adaptation.h"
#include "proof/lffc_run.h"

namespace valvemap::proof {

struct LffcDriftOptions {
  sim::FlowGainDrift drift{-0.10, 60.0};  // -10 % over 60 s (erosion or hot oil)
  MapAdaptationOptions adaptation;
  int velocity_half_window = 25;  // the flow estimate's LVDT slope: 51 readings, 50 ms

  Expected<void> Validate() const;
};

struct LffcDriftCase {
  LffcCase spec;
  double start_s = 0.0, end_s = 0.0;  // on the session's clock [s]
  double flow_gain_start = 1.0, flow_gain_end = 1.0;
  LffcScore fixed, adapted;
  std::array<std::uint32_t, 2> updates{};           // accepted updates during the case (meter-in, -out)
  std::array<double, 4> ratios_in{}, ratios_out{};  // C1, C2, C4, C5 over exported, at the case's end
};

// The figures the drift run is judged by: the in-zone cases (in zone in both runs), how many of
// them are within the 10 % bound (thesis Sec. 5.5.1) with adaptation and without, and by how
// much the worst and the mean case exceed it without.
struct LffcDriftSummary {
  int in_zone = 0, adapted_within = 0, fixed_within = 0;
  double fixed_worst_pct = 0.0, adapted_worst_pct = 0.0;  // the largest mean %RSRE
  double fixed_mean_pct = 0.0, adapted_mean_pct = 0.0;    // the mean of the cases' mean %RSRE
};
LffcDriftSummary SummariseDrift(const std::vector<LffcDriftCase>& cases);

// The constant-velocity cases of `cases` (others are skipped) as a drift session. kUsage for
// options out of range; kBadInput when the update cannot start from the controller's maps.
Expected<std::vector<LffcDriftCase>> RunLffcDriftMatrix(const sim::Rig& rig,
                                                        const vm_feedforward_controller& controller,
                                                        const std::vector<LffcCase>& cases, const LffcOptions& options,
                                                        const LffcDriftOptions& drift);

}  // namespace valvemap::proof

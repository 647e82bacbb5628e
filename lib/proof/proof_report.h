// What people and CI read from the closed-loop runs: text tables beside the thesis's figures,
// JSON documents, and one PNG per case.
//
// `valvesim lffc --json` / `-o FILE`, schema valvemap/lffc/1:
//   provenance                  tool, version, inputs (documents, SHA-256), options, date
//   temperature_degC, seed      of the run
//   method                      {velocity_filter, preview, rsre, evaluated, in_zone_rule, tip_link_length_m}
//                               (text: how the figures are read, lffc_run.h)
//   cases[]                     {name, group, reference_model, supply_Pa, velocity_rad_s,
//                                frequency_Hz, mean_rsre_pct, max_rsre_pct, evaluated_s,
//                                in_zone_fraction, in_zone, thesis_pct (where the thesis prints
//                                one), drift_deg and tip_error_m (sinusoids), preview_s (the
//                                controller's preview, 0 without), and with preview on the same
//                                case without it: mean_rsre_no_preview_pct, max_rsre_no_preview_pct,
//                                in_zone_fraction_no_preview, drift_no_preview_deg and
//                                tip_error_no_preview_m (sinusoids)}
//                                (every figure with preview when it is on)
//   summary                     {in_zone_cases, in_zone_within_10pct, sinusoids_within_thesis}
// `valvesim mrc-step --json`, schema valvemap/mrc-step/1:
//   provenance, temperature_degC, seed
//   cases[]                     {name, step_m, supply_Pa, rise_time_s, overshoot_pct,
//                                steady_state_error_pct, settling_time_s, rose,
//                                reference_rise_time_s, saturated_s}
//   rise_time_spread_s[]        {step_m, spread_s} (thesis: < 0.1 s)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "proof/lffc_drift.h"
#include "proof/lffc_run.h"
#include "proof/mrc_step.h"

namespace valvemap::proof {

// The table: one line per case with the thesis's figure beside it, then the summary lines.
std::string LffcTable(const std::vector<LffcResult>& results, const LffcOptions& options);
// The document's body after schema and provenance.
nlohmann::ordered_json LffcJson(const std::vector<LffcResult>& results, const LffcOptions& options);
// <directory>/lffc_<name>.png per case: desired and measured angular velocity [rad/s] against
// time [s], the evaluated window shaded by markers. Creates the directory. Returns the paths.
Expected<std::vector<std::string>> WriteLffcPlots(const std::vector<LffcResult>& results, const std::string& directory);

// <directory>/lffc_<name>.csv per case, one row per control period in the rig-log format
// (log/csv_writer.h), metadata case, group, preview_s: t [s], theta_d, theta [rad] (desired, measured;
// these three to 17 digits, so `valvesim score-lffc` reads the figures back exactly), w_d, w [rad/s]
// (desired, measured: the scoring filter's), ps, p1, dp [MPa] (supply, blank side, the active
// edge's drop), q_d [L/min] (desired blank-side flow), x_cmd, x [mm] (spool command, LVDT),
// in_zone, evaluated (0/1), rsre_pct (%RSRE of the period).
Expected<std::vector<std::string>> WriteLffcRecordings(const std::vector<LffcResult>& results,
                                                       const std::string& directory);

// valvesim lffc --drift: one line per case (session time, flow gain, mean %RSRE with the
// exported maps and with the online update, updates taken), then the summary against 10 %.
std::string LffcDriftTable(const std::vector<LffcDriftCase>& cases, const LffcOptions& options,
                           const LffcDriftOptions& drift);
// `valvesim lffc --drift --json`, schema valvemap/lffc-drift/1, after schema and provenance:
//   drift {change, ramp_s}, adaptation {bound, forgetting, covariance_initial, covariance_max, common_drift,
//   steady_window_s, steady_tolerance, velocity_window_s}, cases[] {name, supply_Pa,
//   velocity_rad_s, start_s, end_s, flow_gain_start, flow_gain_end, mean_rsre_fixed_pct,
//   mean_rsre_adapted_pct, max_rsre_fixed_pct, max_rsre_adapted_pct, in_zone, updates_meter_in,
//   updates_meter_out, ratios_meter_in[4], ratios_meter_out[4] (C1, C2, C4, C5 over exported)},
//   summary {in_zone_cases, adapted_within_10pct, fixed_within_10pct, fixed_worst_pct,
//   adapted_worst_pct, fixed_mean_pct, adapted_mean_pct}
nlohmann::ordered_json LffcDriftJson(const std::vector<LffcDriftCase>& cases, const LffcDriftOptions& drift);

std::string MrcStepTable(const MrcStepSummary& summary, const MrcStepOptions& options);
nlohmann::ordered_json MrcStepJson(const MrcStepSummary& summary, const MrcStepOptions& options);
// <directory>/mrc_step_<name>.png per case: command, reference model and spool [mm] against time.
Expected<std::vector<std::string>> WriteMrcStepPlots(const MrcStepSummary& summary, const std::string& directory);
// <directory>/mrc_step_<name>.csv per case, one row per control period (rig-log format): t [s],
// x_cmd [m] (command), x [m] (the true spool position the figures are read from: the LVDT's
// noise is no property of the controller), these three to 17 digits so `valvesim score-step`
// reads the figures back exactly; x_ref [mm] (reference model), lvdt_reading [mm] (the reading the
// controller used), v [V].
Expected<std::vector<std::string>> WriteMrcStepRecordings(const MrcStepSummary& summary, const std::string& directory);

}  // namespace valvemap::proof

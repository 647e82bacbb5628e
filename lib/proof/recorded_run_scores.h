// The closed-loop figures read from recorded runs (`valvesim score-lffc`, `score-step`), so a
// real rig's logs are judged exactly as the virtual rig's runs are: the LFFC figures by
// lffc_score.h, the spool-step figures by step_metrics.h, the functions the live runs use.
//
// score-lffc reads roles t, theta (measured arm angle), theta_d (desired arm angle) and, when the
// log has a column named "in_zone" (0/1: the runtime's vm_feedforward_step in_zone as the
// controller logged it), the in-zone fraction; without it the in-zone fraction is not reported.
// score-step reads roles t, x_cmd (spool command) and x (spool position): the step is the first
// change of the command (initial value: the command before it), and the figures are those of x.
//
// `--json` documents:
//   valvemap/score-lffc/1: provenance, method (as valvemap/lffc/1), tip_link_length_m,
//     runs[] {file, rows, mean_rsre_pct, max_rsre_pct, evaluated_s, in_zone_fraction and in_zone
//     (only with an in_zone column), drift_deg, tip_error_m}
//   valvemap/score-step/1: provenance, runs[] {file, step_m, step_time_s, rise_time_s, rose,
//     overshoot_pct, steady_state_error_pct, settling_time_s}
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"
#include "proof/lffc_score.h"
#include "proof/step_metrics.h"

namespace valvemap::proof {

struct RecordedLffcScore {
  std::string source;
  std::size_t rows = 0;
  double period_s = 0.0;
  bool zone_recorded = false;
  LffcScore score;
};

// kBadInput "file: ..." when the record is too short for the velocity filter or its time axis
// is not uniform. Precondition: the recording has t, theta and theta_d.
Expected<RecordedLffcScore> ScoreRecordedLffcRun(const Recording& recording, const LffcScoringRules& rules);

struct RecordedStepScore {
  std::string source;
  double step_m = 0.0;
  double step_time_s = 0.0;
  StepMetrics metrics;
};

// kBadInput "file: ..." when the command never changes. Precondition: t, x_cmd and x present.
Expected<RecordedStepScore> ScoreRecordedStep(const Recording& recording);

std::string RecordedLffcTable(const std::vector<RecordedLffcScore>& runs, const LffcScoringRules& rules);
nlohmann::ordered_json RecordedLffcJson(const std::vector<RecordedLffcScore>& runs, const LffcScoringRules& rules);
std::string RecordedStepTable(const std::vector<RecordedStepScore>& runs);
nlohmann::ordered_json RecordedStepJson(const std::vector<RecordedStepScore>& runs);

}  // namespace valvemap::proof

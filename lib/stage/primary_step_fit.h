// Dynamic identification of the primary stage from voltage steps (thesis Sec. 2.2.2):
//   dP/V = K_p / (tau s + 1) (eq 2.19), optional dead time,
// fitted jointly over all steps and supply pressures by output error (stage/response_fit.h),
// the gain constrained to the law K_p = a Ps + b (eq 2.17), or free per run. From steps at one
// supply setting (stage/gain_law.h) a and b are not separable: one K_p is fitted there (per run
// with free gains) and the law is reported as not separable, never as a and b. Mains hum (50/60
// Hz) is removed from each record first (signal/mains_removal.h); the start comes from the
// step features (gain per run, 63 % time).
#pragma once

#include <optional>
#include <vector>

#include "base/error.h"
#include "signal/mains_removal.h"
#include "signal/step_features.h"
#include "stage/gain_law.h"
#include "stage/primary_stage.h"
#include "stage/response_fit.h"
#include "stage/stage_record.h"

namespace valvemap {

struct PrimaryStepOptions {
  bool free_gain = false;  // K_p per run instead of a Ps + b
  bool delay = false;      // fit a dead time
  bool remove_mains = true;
  MainsRemovalOptions mains;
  // Gain law a, b from a static fit: held fixed (needed when all steps share one supply
  // pressure and the gain is not free).
  std::optional<PrimaryStageModel> gain_law;
  StepFeatureOptions features;

  // kUsage error naming the bad field (of mains or features).
  Expected<void> Validate() const;
};

struct PrimaryStepFit {
  PrimaryStageModel model;  // one supply setting: slope 0, offset K_p there, supply range that pressure
  GainLaw gain_law;         // a, b with errors and intervals, or (not separable) K_p at the one setting
  // slope_per_V, offset_Pa_per_V | gain_<run>_Pa_per_V... (--free-gain) | gain_Pa_per_V (one
  // supply setting), tau_s, [delay_s]
  std::vector<std::string> parameter_names;
  ResponseFit fit;
  std::vector<double> supply_Pa;        // per run
  std::vector<MainsEstimate> mains;     // per run, when removed
  std::vector<ResponseRecord> records;  // what was fitted (after mains removal)
};

// kBadInput when a run has no supply pressure (gain law) or a step feature check fails (flat,
// never settles, shorter than the time constant).
Expected<PrimaryStepFit> FitPrimaryStep(const std::vector<StageRecord>& runs, const PrimaryStepOptions& options);

// Builds the fitted records (input, output, ts) of stage records.
ResponseRecord ToResponseRecord(const StageRecord& record);

// The input level before the record's step (mean of the samples before the change point of
// signal/step_features.h), the rest level a simulation of a noisy measured input starts from.
double RestInput(const ResponseRecord& record);

// A run not used for fitting, simulated with a fitted model.
struct ValidationRun {
  ResponseRecord record;  // as compared (after mains removal for the primary stage)
  std::vector<double> simulated;
  FitQuality quality;
};

// The record a primary-stage fit sees: mains hum removed when options.remove_mains (the
// estimate is stored in `mains` when given). kBadInput when the record is too short for it.
Expected<ResponseRecord> PreparePrimaryRecord(const StageRecord& run, const PrimaryStepOptions& options,
                                              MainsEstimate* mains);

// Fit % of `model` on `runs` (gain from the law at each run's supply pressure). kBadInput when
// a run has no supply pressure.
Expected<std::vector<ValidationRun>> ValidatePrimaryStep(const PrimaryStageModel& model,
                                                         const std::vector<StageRecord>& runs,
                                                         const PrimaryStepOptions& options);

}  // namespace valvemap

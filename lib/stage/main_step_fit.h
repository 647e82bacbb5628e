// Dynamic identification of the main stage from step tests (thesis Sec. 2.2.3):
//   m x'' + beta x' + k x = A_p dP                               (eq 2.34)
// The input is either the measured activation pressure dP [Pa], or the command voltage [V]
// through an identified primary stage, dP = K_T K_p(Ps) V / (tau_p s + 1) (eqs 2.17, 2.19,
// 2.36). Any of m, beta, k can be held fixed (the thesis measures m and k and identifies beta).
// With voltage input and runs at several temperatures, a factor K_T per temperature is fitted
// and the eq 2.28 form through them (stage/temperature_factor.h; valid inside the tested
// range only). Runs whose spool does not move (range below the motion threshold) are not
// fitted: they bound the stiction force.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "stage/main_stage.h"
#include "stage/primary_stage.h"
#include "stage/primary_step_fit.h"
#include "stage/response_fit.h"
#include "stage/saturation_estimate.h"
#include "stage/stage_record.h"

namespace valvemap {

struct MainStepOptions {
  // Held parameters by name: "m_kg", "beta_Ns_per_m", "k_N_per_m".
  std::map<std::string, double> fixed;
  std::optional<PrimaryStageModel> primary;  // input is the command voltage when given
  double pilot_area_m2 = 0.0;                // A_p [m^2]
  double motion_threshold_m = 2e-5;          // spool range below this: no motion (stiction)
  int max_iterations = 100;

  // kUsage error for an unknown fixed name, a non-positive value or area, or a primary stage
  // with K_T to fit and k free (K_T and k only appear as K_T / k in the gain).
  Expected<void> Validate(bool fits_temperature_factor) const;
};

struct NoMotionRun {
  std::string name;
  double command_force_N = 0.0;  // A_p x the commanded steady dP (K_T = 1 for voltage input)
};

struct MainStepFit {
  MainStageModel model;
  std::vector<std::string> parameter_names;  // m_kg, beta_Ns_per_m, k_N_per_m, [k_t_<T>...]
  ResponseFit fit;
  std::vector<ResponseRecord> records;      // the runs fitted (moving ones)
  std::vector<double> temperatures_degC;    // per fitted run, when known
  std::vector<double> temperature_factors;  // K_T per fitted run (1 when not fitted)
  std::vector<NoMotionRun> no_motion;
  SaturationEstimate spool_travel;  // from the end-stop runs, when given (model.spool_limit_m)
};

// The held parameters of `sysid step --fix NAME=VALUE` items (SI): m, beta and k stand for
// m_kg, beta_Ns_per_m and k_N_per_m (eq 2.34); any other name is kept for
// MainStepOptions::Validate to refuse. kUsage when an item has no '=' or its value is not a
// number ("--fix k=3.7e: the value is not a number").
Expected<std::map<std::string, double>> ParseFixedParameters(const std::vector<std::string>& items);

// kBadInput when no run moves, a fitted run fails the step checks (flat, never settles, shorter
// than the time constant), a voltage run has no supply pressure, or runs at several
// temperatures lack a temperature where K_T is fitted.
Expected<MainStepFit> FitMainStep(const std::vector<StageRecord>& runs, const MainStepOptions& options);

// Fit % of `model` on runs not used for fitting (voltage input through options.primary when
// given, with K_T from the model's factor at the run's temperature, else 1). kBadInput when a
// voltage run has no supply pressure or its temperature is outside K_T's validity range.
Expected<std::vector<ValidationRun>> ValidateMainStep(const MainStageModel& model, const std::vector<StageRecord>& runs,
                                                      const MainStepOptions& options);

}  // namespace valvemap

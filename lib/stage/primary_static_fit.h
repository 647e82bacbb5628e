// Static identification of the primary stage (thesis Sec. 2.2.1, Figs. 2.16-2.17):
//  1. in each staircase test (command held at levels, e.g. 0 -> 2.5 V in 0.5 V steps every
//     5 s) the steady dP of every level: the mean over the last `settled_fraction` of it;
//  2. per supply pressure, a line dP = K_p V + c through the levels inside the linear range
//     (saturation beyond: a level more than `saturation_tolerance` below the line of the lower
//     levels ends the range);
//  3. the gain law K_p = a Ps + b (eq 2.17) through the per-run slopes, with standard errors,
//     95 % intervals (n - 2 degrees of freedom) and R^2; from staircases at one supply setting
//     (stage/gain_law.h) a and b are not separable and K_p there is what is fitted;
//  4. from ramp tests (command rising then falling), the hysteresis: the largest gap between the
//     rising and falling branches at equal command, in % of the dP span.
#pragma once

#include <optional>
#include <vector>

#include "base/error.h"
#include "stage/gain_law.h"
#include "stage/primary_stage.h"
#include "stage/saturation_estimate.h"
#include "stage/stage_record.h"

namespace valvemap {

struct PrimaryStaticOptions {
  double settled_fraction = 0.5;       // last part of each level averaged
  double level_tolerance_V = 0.02;     // command noise within one level
  double saturation_tolerance = 0.05;  // relative shortfall from the line that marks saturation

  Expected<void> Validate() const;
};

struct StaticLevel {
  double voltage_V = 0.0;
  double dp_Pa = 0.0;      // mean over the settled part
  double spread_Pa = 0.0;  // sample standard deviation there
  bool in_linear_range = true;
};

struct StaticRun {
  std::string name;
  double supply_Pa = 0.0;
  std::vector<StaticLevel> levels;
  double gain_Pa_per_V = 0.0;     // slope K_p(Ps)
  double gain_se_Pa_per_V = 0.0;  // its standard error
  double bias_Pa = 0.0;           // dP at V = 0 (removed before the gain law, as in the thesis)
  double r_squared = 0.0;
  double linear_range_V = 0.0;   // largest |V| inside the linear range
  bool saturation_seen = false;  // a level beyond the linear range was found
};

struct PrimaryStaticFit {
  PrimaryStageModel model;  // tau_s = 0 (statics only)
  GainLaw gain_law;
  std::vector<StaticRun> runs;
  std::optional<double> hysteresis_pct;  // from the ramps, when given
  SaturationEstimate saturation;         // the command saturation V_s, from the ramps
};

// kBadInput when a run has no supply pressure or fewer than 3 levels; when a ramp has no rising
// and falling branch or too few samples for the saturation (stage/saturation_estimate.h).
Expected<PrimaryStaticFit> FitPrimaryStatic(const std::vector<StageRecord>& staircases,
                                            const std::vector<StageRecord>& ramps,
                                            const PrimaryStaticOptions& options = {});

// Least-squares line y = slope x + intercept with the slope's and intercept's standard errors
// and R^2. Precondition: at least two distinct x.
struct LineFit {
  double slope = 0.0, intercept = 0.0, slope_se = 0.0, intercept_se = 0.0, r_squared = 0.0;
};
LineFit FitLine(std::span<const double> x, std::span<const double> y);

}  // namespace valvemap

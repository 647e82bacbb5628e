// The tables `sysid static` and `sysid step` print (their stdout; the documents hold the same
// figures, SI): the primary stage's gain law (eq 2.17) and lag (eq 2.19), the main stage
// (eq 2.34) and the valve's corner plants (eqs 2.36-2.38), each headed by the tool's name.
// Numbers as stage/stage_table_format.h.
#pragma once

#include <string>
#include <vector>

#include "stage/main_step_fit.h"
#include "stage/primary_static_fit.h"
#include "stage/primary_step_fit.h"
#include "stage/valve_plant.h"

namespace valvemap::stage {

// "  validation run.csv: fit 97.1 %, RMS 3.2e+04 Pa" per run not used for fitting.
std::string ValidationTable(const std::vector<ValidationRun>& runs, const std::string& unit);

// The gain law from the staircases: per staircase its supply, levels, K_p, bias, R^2 and linear
// range, then the law (a, b or K_p), its R^2, the linear range and supplies, the command
// saturation and the hysteresis from the ramps.
std::string PrimaryStaticTable(const std::string& tool, const PrimaryStaticFit& fit);

// The primary-stage fit of `runs` recordings: parameters with their intervals (a, b marked held
// when `gain_law_held`), the gain law, tau and dead time, per-run fit and mains removed, the
// overall fit and its residual whiteness, then the validation runs.
std::string PrimaryStepTable(const std::string& tool, const PrimaryStepFit& fit, std::size_t runs, bool gain_law_held,
                             const std::vector<ValidationRun>& validation);

// The main-stage fit: m, beta*, k (held ones marked fixed) and any K_T with their intervals, A_p,
// the poles, K_T(T), runs that did not move, the spool travel, stiction, per-run fit, the overall
// fit, then the validation runs.
std::string MainStepTable(const std::string& tool, const MainStepFit& fit, const MainStepOptions& options,
                          const std::vector<ValidationRun>& validation);

// The combined plant's line (eq 2.36) and one line per corner plant: supply, temperature, K_T
// and G(s) in m/V.
std::string CornerPlantTable(const std::string& tool, const std::vector<CornerPlant>& corners);

}  // namespace valvemap::stage

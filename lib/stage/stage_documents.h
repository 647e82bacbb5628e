// The JSON documents of the stage fits, field by field (units in the names, SI):
//
// valvemap/primary-stage/1 (sysid static / step --stage primary)
//   gain_law          {separable, slope_per_V (a), offset_Pa_per_V (b), slope_se_per_V,
//                      offset_se_Pa_per_V, slope_ci95_per_V, offset_ci95_Pa_per_V [low, high], dof,
//                      [r_squared]} (held from --gain-law: held true, errors 0, no interval): K_p = a Ps + b [Pa/V]
//                      (eq 2.17); not separable (one supply setting): slope_per_V and offset_Pa_per_V null, note,
//                      supply_Pa, gain_Pa_per_V (K_p there), gain_se_Pa_per_V, gain_ci95_Pa_per_V, dof
//   tau_s, [tau_se_s, tau_ci95_s], delay_s, pole_rad_s    first-order dynamics (eq 2.19; step only)
//   uncertainty       {method, identifiable, singular_values, weakest_direction, samples,
//                      variance_inflation, effective_samples, dof}             (step)
//   linear_range_V, supply_range_Pa [min, max], [hysteresis_pct]   validity
//   saturation_V, saturation_se_V (null, with saturation_note, when the ramps stay linear)
//                                                                  (static; saturation_estimate.h)
//   fit               {method, fit_pct, rms_Pa, residual_white, max_autocorrelation,
//                      runs[] {file, supply_Pa, fit_pct, rms_Pa, [gain_Pa_per_V], [mains_Hz,
//                      mains_amplitude_Pa]}}                         (step)
//   static_runs[]     {file, supply_Pa, gain_Pa_per_V, gain_se_Pa_per_V, bias_Pa, r_squared,
//                      linear_range_V, saturation_seen, levels[] {voltage_V, dp_Pa, spread_Pa,
//                      in_linear_range}}                              (static)
// valvemap/main-stage/1 (sysid step --stage main)
//   m_kg, beta_Ns_per_m, k_N_per_m, pilot_area_m2; standard_errors {same names} (fixed: 0;
//   null when unidentifiable); ci95 {same names: [low, high]}; uncertainty (as above); fixed [names]; input "pressure"
//   | "voltage" poles_rad_s [[re, im]...], time_constants_s [...], dominant_pole_rad_s, fit_pct, rms_m
//   temperature_factor {c2_per_degC2, c1_per_degC, c0, valid_min_degC, valid_max_degC, note}
//   spool_limit_m, spool_limit_se_m (null, with spool_limit_note, when no run reaches an end stop)
//   stiction {force_N (largest command force with no motion), runs [{file, command_force_N}]}
//   runs[] {file, [temperature_degC], k_t, fit_pct, rms_m}
// valvemap/valve-plant/1 (sysid step --stage valve): X/V = K_T K_p(Ps) A_p / ((tau_p s + 1)
//   (m s^2 + beta s + k)) (eq 2.36)
//   primary {slope_per_V, offset_Pa_per_V, tau_s}, main {m_kg, beta_Ns_per_m, k_N_per_m,
//   pilot_area_m2}, [temperature_factor], operating_range {supply_min_Pa, supply_max_Pa,
//   temperature_min_degC, temperature_max_degC}
//   corners[] {name, supply_Pa, temperature_degC, k_t, numerator [...], denominator [...]
//              (descending powers of s, m/V), dc_gain_m_per_V, poles_rad_s}
// valvemap/process-model/1 (sysid fit)
//   model "p2ud" | "arx:3,2,1", ts_s, method
//   process models: parameters {gain, tp1_s | tw_s, zeta, ..., [tz_s], [delay_s], offset},
//     standard_errors {same names}, ci95 {same names: [low, high], when identified},
//     uncertainty {method, identifiable, singular_values, weakest_direction, samples,
//     variance_inflation, effective_samples, dof}, numerator / denominator (descending powers of
//     s), delay_s, poles_rad_s
//   ARX: a [a1..], b [b1..], constant, nk, standard_errors [...], poles_z (discrete), one_step_rms
//   estimation {samples, fit_pct, rms}, validation {source, samples, fit_pct, rms} (rms in the
//   output's unit)
// Fit % everywhere is 100 (1 - NRMSE) of the SIMULATED response (stage/fit_quality.h).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/error.h"
#include "stage/input_output_fit.h"
#include "stage/main_step_fit.h"
#include "stage/primary_static_fit.h"
#include "stage/primary_step_fit.h"
#include "stage/valve_plant.h"

namespace valvemap {

inline constexpr const char* kFitMethod =
    "output error: fit % = 100 (1 - NRMSE) of the simulated response (not one-step prediction)";

// Bodies of the documents (the caller puts schema and provenance in front).
nlohmann::ordered_json PrimaryStaticBody(const PrimaryStaticFit& fit);
nlohmann::ordered_json PrimaryStepBody(const PrimaryStepFit& fit);
nlohmann::ordered_json MainStageBody(const MainStepFit& fit, const MainStepOptions& options);
nlohmann::ordered_json ValvePlantBody(const ValvePlant& plant, const OperatingRange& range,
                                      const std::vector<CornerPlant>& corners);

// The "validation" list: {file, fit_pct, <rms_name>} per run not used for fitting; rms_name
// carries the unit (rms_Pa for the primary stage, rms_m for the main stage).
nlohmann::ordered_json ValidationJson(const std::vector<ValidationRun>& runs, const char* rms_name);

nlohmann::ordered_json InputOutputBody(const InputOutputFit& fit, const InputOutputFitOptions& options, double ts_s);

// The "uncertainty" block of a document: how the standard errors were made
// (signal/parameter_covariance.h), the identifiability check and, when computed, the samples,
// variance inflation, effective samples and degrees of freedom.
nlohmann::ordered_json UncertaintyJson(const Identifiability& identifiability,
                                       const std::optional<ParameterCovariance>& uncertainty);

// Poles as [[re, im], ...].
nlohmann::ordered_json PolesJson(const std::vector<std::complex<double>>& poles);

// The primary stage of a valvemap/primary-stage/1 document (ReadDocument). `need_dynamics`:
// tau_s must be present (a step fit), else kBadInput naming the file.
Expected<PrimaryStageModel> ReadPrimaryStage(const std::string& path, bool need_dynamics);

// The main stage of a valvemap/main-stage/1 document (with its temperature factor, if any).
// kBadInput naming the file and the missing field.
Expected<MainStageModel> ReadMainStage(const std::string& path);

// The command saturation V_s [V] of a primary-stage document (saturation_V), nullopt when it was
// not identified (null or absent: the note says why, returned in `note`).
Expected<std::optional<double>> ReadCommandSaturation(const std::string& path, std::string& note);

}  // namespace valvemap

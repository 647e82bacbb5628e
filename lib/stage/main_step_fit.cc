#include "stage/main_step_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "signal/step_features.h"
#include "stage/temperature_factor.h"
#include "stage/thesis_parameters.h"

namespace valvemap {
namespace {

constexpr const char* kNames[] = {"m_kg", "beta_Ns_per_m", "k_N_per_m"};

std::string TemperatureName(double t) {
  char name[48];
  std::snprintf(name, sizeof name, "k_t_%.2f_degC", t);
  return name;
}

}  // namespace

Expected<std::vector<ValidationRun>> ValidateMainStep(const MainStageModel& model, const std::vector<StageRecord>& runs,
                                                      const MainStepOptions& options) {
  std::vector<ValidationRun> validation;
  for (const StageRecord& run : runs) {
    ResponseRecord record = ToResponseRecord(run);
    record.rest_input = RestInput(record);
    LtiResponse response{model.PositionFromPressure(), 0.0, 0.0};
    if (options.primary) {
      if (!run.supply_Pa) return BadInput(run.name + ": no supply pressure, needed for the primary stage's gain");
      double factor = 1.0;
      if (model.temperature_factor && run.temperature_degC) {
        const std::optional<double> k_t = model.temperature_factor->At(*run.temperature_degC);
        if (!k_t) {
          return BadInput(run.name + ": temperature " + std::to_string(*run.temperature_degC) +
                          " degC is outside the range K_T was fitted on; K_T is never extrapolated");
        }
        factor = *k_t;
      }
      response = {Multiply(options.primary->TransferFunctionAt(*run.supply_Pa, factor), response.g),
                  options.primary->delay_s, 0.0};
    }
    std::vector<double> simulated = SimulateRecord(record, response);
    const FitQuality quality = EvaluateFit(record.y, simulated);
    validation.push_back({std::move(record), std::move(simulated), quality});
  }
  return validation;
}

Expected<void> MainStepOptions::Validate(bool fits_temperature_factor) const {
  for (const auto& [name, value] : fixed) {
    if (std::find(std::begin(kNames), std::end(kNames), name) == std::end(kNames)) {
      return UsageError("--fix " + name +
                        ": unknown parameter (expected m_kg, beta_Ns_per_m or k_N_per_m; m, beta, k accepted)");
    }
    if (!(value > 0.0)) return UsageError("--fix " + name + ": must be positive");
  }
  if (!(pilot_area_m2 > 0.0)) return UsageError("pilot area A_p must be positive");
  if (!(motion_threshold_m > 0.0)) return UsageError("motion threshold must be positive");
  if (fits_temperature_factor && !fixed.contains("k_N_per_m")) {
    return UsageError("fitting K_T across temperatures needs k fixed (--fix k=...): K_T and k only appear as K_T / k");
  }
  return {};
}

Expected<MainStepFit> FitMainStep(const std::vector<StageRecord>& runs, const MainStepOptions& options) {
  VALVEMAP_CHECK(!runs.empty());
  MainStepFit result;
  std::vector<double> static_gains, t63s;  // x per unit force, step 63 % time
  std::vector<double> supplies;
  for (const StageRecord& run : runs) {
    if (options.primary && !run.supply_Pa) {
      return BadInput(run.name +
                      ": no supply pressure (a 'ps' column or '# supply pressure: ...' metadata); "
                      "the primary stage's gain K_p = a Ps + b needs it");
    }
    ResponseRecord record = ToResponseRecord(run);
    const auto [x_low, x_high] = std::minmax_element(record.y.begin(), record.y.end());
    if (*x_high - *x_low < options.motion_threshold_m) {
      const double input = record.u.back() - record.u.front();
      const double dp = options.primary ? options.primary->PressureFromVoltage(input, *run.supply_Pa) : input;
      result.no_motion.push_back({run.name, std::abs(dp) * options.pilot_area_m2});
      continue;
    }
    Expected<StepFeatures> features = ExtractStepFeatures(record.u, record.y, record.ts_s, run.name);
    if (!features) return std::unexpected(features.error());
    record.rest_input = features->initial_input;
    const double force_per_input =
        options.pilot_area_m2 * (options.primary ? options.primary->GainAt(*run.supply_Pa) : 1.0);
    static_gains.push_back(features->gain / force_per_input);
    t63s.push_back(features->t63_s);
    supplies.push_back(run.supply_Pa.value_or(0.0));
    if (run.temperature_degC) result.temperatures_degC.push_back(*run.temperature_degC);
    result.records.push_back(std::move(record));
  }
  if (result.records.empty()) {
    return BadInput("no run moved the spool (range below " + std::to_string(options.motion_threshold_m) +
                    " m in every run): nothing to fit; all commands are below the stiction threshold");
  }
  const std::set<double> temperatures(result.temperatures_degC.begin(), result.temperatures_degC.end());
  const bool fit_k_t = options.primary && temperatures.size() >= 2;
  if (fit_k_t && result.temperatures_degC.size() != result.records.size()) {
    return BadInput(
        "runs at several temperatures, but not every run gives one (a 'temp' column or '# temperature: ...')");
  }
  if (Expected<void> valid = options.Validate(fit_k_t); !valid) return std::unexpected(valid.error());

  // Start: k from the static gain, beta from the dominant time constant (tau ~ beta / k for a
  // heavily overdamped spool), m the thesis's measured mass unless given.
  std::vector<double> sorted_gains = static_gains, sorted_t63 = t63s;
  std::sort(sorted_gains.begin(), sorted_gains.end());
  std::sort(sorted_t63.begin(), sorted_t63.end());
  const auto value_or = [&](const char* name, double start) {
    const auto it = options.fixed.find(name);
    return it != options.fixed.end() ? it->second : start;
  };
  const double k0 = value_or("k_N_per_m", 1.0 / sorted_gains[sorted_gains.size() / 2]);
  const double tau0 = sorted_t63[sorted_t63.size() / 2];
  const double m0 = value_or("m_kg", thesis::kSpoolMass_kg);
  const double beta0 = value_or("beta_Ns_per_m", std::max(k0 * tau0, 2.0 * std::sqrt(m0 * k0)));
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<FitParameter> parameters{
      {"m_kg", m0, m0 * 1e-6, inf, options.fixed.contains("m_kg")},
      {"beta_Ns_per_m", beta0, beta0 * 1e-6, inf, options.fixed.contains("beta_Ns_per_m")},
      {"k_N_per_m", k0, k0 * 1e-6, inf, options.fixed.contains("k_N_per_m")}};
  std::vector<int> run_factor(result.records.size(), -1);
  if (fit_k_t) {
    std::vector<double> levels(temperatures.begin(), temperatures.end());
    for (std::size_t t = 0; t < levels.size(); ++t) {
      // K_T start: the gain each run shows against the spring: x_ss k / (A_p K_p V).
      double sum = 0.0;
      int count = 0;
      for (std::size_t r = 0; r < result.records.size(); ++r) {
        if (result.temperatures_degC[r] != levels[t]) continue;
        run_factor[r] = static_cast<int>(parameters.size());
        sum += static_gains[r] * k0;
        ++count;
      }
      parameters.push_back({TemperatureName(levels[t]), sum / count, 1e-6, inf});
    }
  }

  const std::optional<PrimaryStageModel> primary = options.primary;
  const double area = options.pilot_area_m2;
  const ResponseModel model = [=](std::span<const double> p, std::size_t run) {
    const TransferFunction stage{{area}, {p[0], p[1], p[2]}};
    if (!primary) return LtiResponse{stage, 0.0, 0.0};
    const double factor = run_factor[run] >= 0 ? p[static_cast<std::size_t>(run_factor[run])] : 1.0;
    return LtiResponse{Multiply(primary->TransferFunctionAt(supplies[run], factor), stage), primary->delay_s, 0.0};
  };
  ResponseFitOptions fit_options;
  fit_options.max_iterations = options.max_iterations;
  if (fit_k_t) {
    for (std::size_t r = 0; r < result.records.size(); ++r)
      fit_options.run_parameters.push_back({0, 1, 2, run_factor[r]});
  }
  Expected<ResponseFit> fitted = FitResponse(result.records, parameters, model, fit_options);
  if (!fitted) return std::unexpected(fitted.error());
  result.fit = std::move(*fitted);
  for (const FitParameter& p : parameters) result.parameter_names.push_back(p.name);

  const std::vector<double>& p = result.fit.parameters;
  result.model.m_kg = p[0];
  result.model.beta_Ns_per_m = p[1];
  result.model.k_N_per_m = p[2];
  result.model.pilot_area_m2 = area;
  for (std::size_t r = 0; r < result.records.size(); ++r) {
    result.temperature_factors.push_back(run_factor[r] >= 0 ? p[static_cast<std::size_t>(run_factor[r])] : 1.0);
  }
  if (fit_k_t) {
    result.model.temperature_factor = FitTemperatureFactor(result.temperatures_degC, result.temperature_factors);
  }
  if (!result.no_motion.empty()) {
    result.model.stiction_force_N =
        std::max_element(result.no_motion.begin(), result.no_motion.end(), [](const auto& a, const auto& b) {
          return a.command_force_N < b.command_force_N;
        })->command_force_N;
  }
  return result;
}

Expected<std::map<std::string, double>> ParseFixedParameters(const std::vector<std::string>& items) {
  std::map<std::string, double> fixed;
  for (const std::string& item : items) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) return UsageError("--fix " + item + ": expected NAME=VALUE, e.g. m=0.2174");
    std::string name = item.substr(0, equals);
    if (name == "m") name = "m_kg";
    if (name == "beta") name = "beta_Ns_per_m";
    if (name == "k") name = "k_N_per_m";
    try {
      std::size_t used = 0;
      fixed[name] = std::stod(item.substr(equals + 1), &used);
      if (used != item.size() - equals - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      return UsageError("--fix " + item + ": the value is not a number");
    }
  }
  return fixed;
}

}  // namespace valvemap

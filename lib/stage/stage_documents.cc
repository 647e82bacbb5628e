#include "stage/stage_documents.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "base/json_document.h"

namespace valvemap {
namespace {

nlohmann::ordered_json GainLawJson(const PrimaryStageModel& model) {
  return {{"slope_per_V", model.slope_per_V}, {"offset_Pa_per_V", model.offset_Pa_per_V}};
}

nlohmann::ordered_json Interval(double value, double half_width) { return {value - half_width, value + half_width}; }

// A fitted law with errors and 95 % intervals; not separable: a and b null, K_p at the tested
// pressure instead.
nlohmann::ordered_json GainLawJson(const GainLaw& law) {
  nlohmann::ordered_json json;
  json["separable"] = law.separable;
  if (!law.separable) {
    json["slope_per_V"] = nullptr;
    json["offset_Pa_per_V"] = nullptr;
    json["note"] = law.note;
    json["supply_Pa"] = law.supply_Pa;
    json["gain_Pa_per_V"] = law.gain_Pa_per_V;
    json["gain_se_Pa_per_V"] = law.gain_se_Pa_per_V;
    json["gain_ci95_Pa_per_V"] = Interval(law.gain_Pa_per_V, law.gain_half_width_95_Pa_per_V);
    json["dof"] = law.dof;
    return json;
  }
  json["slope_per_V"] = law.slope_per_V;
  json["offset_Pa_per_V"] = law.offset_Pa_per_V;
  json["slope_se_per_V"] = law.slope_se_per_V;
  json["offset_se_Pa_per_V"] = law.offset_se_Pa_per_V;
  if (law.held) {
    json["held"] = true;
    return json;
  }
  json["slope_ci95_per_V"] = Interval(law.slope_per_V, law.slope_half_width_95_per_V);
  json["offset_ci95_Pa_per_V"] = Interval(law.offset_Pa_per_V, law.offset_half_width_95_Pa_per_V);
  json["dof"] = law.dof;
  return json;
}

// {name: [low, high]}: the 95 % intervals of the fit's first names.size() parameters (the fit
// has its covariance); null for a parameter left on its bound (ResponseFit::on_bound).
nlohmann::ordered_json IntervalsJson(const ResponseFit& fit, std::span<const std::string> names) {
  nlohmann::ordered_json intervals;
  for (std::size_t i = 0; i < names.size(); ++i) {
    intervals[names[i]] =
        fit.on_bound[i] ? nlohmann::ordered_json() : Interval(fit.parameters[i], fit.uncertainty->half_width_95[i]);
  }
  return intervals;
}

nlohmann::ordered_json UncertaintyJson(const ResponseFit& fit) {
  return UncertaintyJson(fit.identifiability, fit.uncertainty);
}

void AddValidity(const PrimaryStageModel& model, nlohmann::ordered_json& body) {
  body["linear_range_V"] = model.linear_range_V;
  body["supply_range_Pa"] = {model.supply_min_Pa, model.supply_max_Pa};
}

nlohmann::ordered_json QualityJson(const FitQuality& quality, const char* rms_name) {
  return {{"fit_pct", quality.fit_pct},
          {rms_name, quality.rms},
          {"residual_white", quality.residual_white},
          {"max_autocorrelation", quality.max_autocorrelation}};
}

std::optional<double> ErrorOf(const ResponseFit& fit, std::size_t i) {
  if (!fit.standard_errors) return std::nullopt;
  return (*fit.standard_errors)[i];
}

nlohmann::ordered_json OptionalNumber(std::optional<double> value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

std::optional<double> Number(const nlohmann::ordered_json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return std::nullopt;
  return object[key].get<double>();
}

// Per record: file, samples, sample period, offset (process models; with its standard error
// where it was fitted: the offsets follow the shared parameters in `fit`), fit % and RMS.
nlohmann::ordered_json RecordFitsJson(const std::vector<RecordFit>& records, const ResponseFit* fit) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t run = 0; run < records.size(); ++run) {
    const RecordFit& record = records[run];
    nlohmann::ordered_json entry{
        {"file", record.record.name}, {"samples", record.record.y.size()}, {"ts_s", record.record.ts_s}};
    entry["offset"] = OptionalNumber(record.offset);
    if (fit) {
      const std::size_t index = fit->parameters.size() - records.size() + run;
      entry["offset_se"] = OptionalNumber(ErrorOf(*fit, index));
    }
    entry["fit_pct"] = record.quality.fit_pct;
    entry["rms"] = record.quality.rms;
    list.push_back(std::move(entry));
  }
  return list;
}

}  // namespace

nlohmann::ordered_json PolesJson(const std::vector<std::complex<double>>& poles) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& p : poles) list.push_back({p.real(), p.imag()});
  return list;
}

// A saturation limit and its standard error, null with the note when the data did not reach it.
void AddSaturation(const SaturationEstimate& estimate, const char* name, const char* se_name, const char* note_name,
                   nlohmann::ordered_json& body) {
  body[name] = OptionalNumber(estimate.value);
  body[se_name] = OptionalNumber(estimate.standard_error);
  if (!estimate.value) body[note_name] = estimate.note;
}

nlohmann::ordered_json PrimaryStaticBody(const PrimaryStaticFit& fit) {
  nlohmann::ordered_json body;
  body["gain_law"] = GainLawJson(fit.gain_law);
  if (fit.gain_law.separable) body["gain_law"]["r_squared"] = fit.gain_law.r_squared;
  AddValidity(fit.model, body);
  if (fit.hysteresis_pct) body["hysteresis_pct"] = *fit.hysteresis_pct;
  AddSaturation(fit.saturation, "saturation_V", "saturation_se_V", "saturation_note", body);
  body["static_runs"] = nlohmann::ordered_json::array();
  for (const StaticRun& run : fit.runs) {
    nlohmann::ordered_json levels = nlohmann::ordered_json::array();
    for (const StaticLevel& level : run.levels) {
      levels.push_back({{"voltage_V", level.voltage_V},
                        {"dp_Pa", level.dp_Pa},
                        {"spread_Pa", level.spread_Pa},
                        {"in_linear_range", level.in_linear_range}});
    }
    body["static_runs"].push_back({{"file", run.name},
                                   {"supply_Pa", run.supply_Pa},
                                   {"gain_Pa_per_V", run.gain_Pa_per_V},
                                   {"gain_se_Pa_per_V", run.gain_se_Pa_per_V},
                                   {"bias_Pa", run.bias_Pa},
                                   {"r_squared", run.r_squared},
                                   {"linear_range_V", run.linear_range_V},
                                   {"saturation_seen", run.saturation_seen},
                                   {"levels", levels}});
  }
  return body;
}

nlohmann::ordered_json PrimaryStepBody(const PrimaryStepFit& fit) {
  nlohmann::ordered_json body;
  body["gain_law"] = GainLawJson(fit.gain_law);
  const std::size_t tau_index = static_cast<std::size_t>(
      std::find(fit.parameter_names.begin(), fit.parameter_names.end(), "tau_s") - fit.parameter_names.begin());
  body["tau_s"] = fit.model.tau_s;
  body["tau_se_s"] = OptionalNumber(ErrorOf(fit.fit, tau_index));
  if (fit.fit.uncertainty) {
    body["tau_ci95_s"] = Interval(fit.model.tau_s, fit.fit.uncertainty->half_width_95[tau_index]);
  }
  body["uncertainty"] = UncertaintyJson(fit.fit);
  body["delay_s"] = fit.model.delay_s;
  body["pole_rad_s"] = -1.0 / fit.model.tau_s;
  AddValidity(fit.model, body);
  nlohmann::ordered_json quality = QualityJson(fit.fit.overall, "rms_Pa");
  quality["method"] = kFitMethod;
  quality["converged"] = fit.fit.summary.IsSolutionUsable();
  quality["solver"] = fit.fit.solver_report;
  quality["runs"] = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    nlohmann::ordered_json run{{"file", fit.records[r].name},
                               {"supply_Pa", fit.supply_Pa[r]},
                               {"fit_pct", fit.fit.per_run[r].fit_pct},
                               {"rms_Pa", fit.fit.per_run[r].rms}};
    if (fit.parameter_names[0].starts_with("gain_") && fit.parameter_names[0] != "gain_Pa_per_V") {  // --free-gain
      run["gain_Pa_per_V"] = fit.fit.parameters[r];
      if (fit.fit.uncertainty) run["gain_se_Pa_per_V"] = fit.fit.uncertainty->standard_errors[r];
    }
    if (r < fit.mains.size()) {
      run["mains_Hz"] = fit.mains[r].frequency_Hz;
      run["mains_amplitude_Pa"] = fit.mains[r].amplitudes.empty() ? 0.0 : fit.mains[r].amplitudes[0];
    }
    quality["runs"].push_back(run);
  }
  body["fit"] = quality;
  return body;
}

nlohmann::ordered_json MainStageBody(const MainStepFit& fit, const MainStepOptions& options) {
  const MainStageModel& model = fit.model;
  nlohmann::ordered_json body;
  body["m_kg"] = model.m_kg;
  body["beta_Ns_per_m"] = model.beta_Ns_per_m;
  body["k_N_per_m"] = model.k_N_per_m;
  body["pilot_area_m2"] = model.pilot_area_m2;
  nlohmann::ordered_json errors;
  nlohmann::ordered_json fixed = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < 3; ++i) {
    errors[fit.parameter_names[i]] = OptionalNumber(ErrorOf(fit.fit, i));
    if (options.fixed.contains(fit.parameter_names[i])) fixed.push_back(fit.parameter_names[i]);
  }
  body["standard_errors"] = errors;
  if (fit.fit.uncertainty) body["ci95"] = IntervalsJson(fit.fit, std::span(fit.parameter_names).first(3));
  body["uncertainty"] = UncertaintyJson(fit.fit);
  body["fixed"] = fixed;
  body["input"] = options.primary ? "voltage" : "pressure";
  const auto poles = model.Poles();
  body["poles_rad_s"] = PolesJson(poles);
  nlohmann::ordered_json time_constants = nlohmann::ordered_json::array();
  for (const auto& p : poles) time_constants.push_back(-1.0 / p.real());
  body["time_constants_s"] = time_constants;
  body["dominant_pole_rad_s"] = model.DominantPole_rad_s();
  body["fit_pct"] = fit.fit.overall.fit_pct;
  body["rms_m"] = fit.fit.overall.rms;
  body["fit"] = QualityJson(fit.fit.overall, "rms_m");
  body["fit"]["method"] = kFitMethod;
  body["fit"]["converged"] = fit.fit.summary.IsSolutionUsable();
  body["fit"]["solver"] = fit.fit.solver_report;
  if (model.temperature_factor) {
    const TemperatureFactor& f = *model.temperature_factor;
    body["temperature_factor"] = {{"c2_per_degC2", f.c2_per_degC2},
                                  {"c1_per_degC", f.c1_per_degC},
                                  {"c0", f.c0},
                                  {"valid_min_degC", f.min_degC},
                                  {"valid_max_degC", f.max_degC},
                                  {"note",
                                   "K_T = c2 T^2 + c1 T + c0 (eq 2.28 form), valid only inside the tested "
                                   "temperatures; never extrapolated"}};
  }
  nlohmann::ordered_json still = nlohmann::ordered_json::array();
  for (const NoMotionRun& run : fit.no_motion)
    still.push_back({{"file", run.name}, {"command_force_N", run.command_force_N}});
  AddSaturation(fit.spool_travel, "spool_limit_m", "spool_limit_se_m", "spool_limit_note", body);
  body["stiction"] = {{"force_N", OptionalNumber(model.stiction_force_N)}, {"runs", still}};
  body["runs"] = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < fit.records.size(); ++r) {
    nlohmann::ordered_json run{{"file", fit.records[r].name}};
    if (r < fit.temperatures_degC.size()) run["temperature_degC"] = fit.temperatures_degC[r];
    run["k_t"] = fit.temperature_factors[r];
    run["fit_pct"] = fit.fit.per_run[r].fit_pct;
    run["rms_m"] = fit.fit.per_run[r].rms;
    body["runs"].push_back(run);
  }
  return body;
}

nlohmann::ordered_json ValvePlantBody(const ValvePlant& plant, const OperatingRange& range,
                                      const std::vector<CornerPlant>& corners) {
  nlohmann::ordered_json body;
  body["model"] = "X/V = K_T K_p(Ps) A_p / ((tau_p s + 1)(m s^2 + beta s + k)), K_p = a Ps + b (eq 2.36)";
  body["primary"] = GainLawJson(plant.primary);
  body["primary"]["tau_s"] = plant.primary.tau_s;
  body["main"] = {{"m_kg", plant.main.m_kg},
                  {"beta_Ns_per_m", plant.main.beta_Ns_per_m},
                  {"k_N_per_m", plant.main.k_N_per_m},
                  {"pilot_area_m2", plant.main.pilot_area_m2}};
  if (plant.main.temperature_factor) {
    const TemperatureFactor& f = *plant.main.temperature_factor;
    body["temperature_factor"] = {{"c2_per_degC2", f.c2_per_degC2},
                                  {"c1_per_degC", f.c1_per_degC},
                                  {"c0", f.c0},
                                  {"valid_min_degC", f.min_degC},
                                  {"valid_max_degC", f.max_degC}};
  }
  body["operating_range"] = {{"supply_min_Pa", range.supply_min_Pa},
                             {"supply_max_Pa", range.supply_max_Pa},
                             {"temperature_min_degC", range.temperature_min_degC},
                             {"temperature_max_degC", range.temperature_max_degC}};
  body["corners"] = nlohmann::ordered_json::array();
  for (const CornerPlant& corner : corners) {
    body["corners"].push_back({{"name", corner.name},
                               {"supply_Pa", corner.supply_Pa},
                               {"temperature_degC", corner.temperature_degC},
                               {"k_t", corner.temperature_factor},
                               {"numerator", corner.g.numerator},
                               {"denominator", corner.g.denominator},
                               {"dc_gain_m_per_V", corner.g.DcGain()},
                               {"poles_rad_s", PolesJson(corner.g.Poles())}});
  }
  return body;
}

nlohmann::ordered_json InputOutputBody(const InputOutputFit& fit, const InputOutputFitOptions& options, double ts_s) {
  nlohmann::ordered_json body;
  body["model"] = options.model;
  body["ts_s"] = ts_s;
  body["method"] = kFitMethod;
  if (fit.process) {
    const ProcessModel& model = fit.process->model;
    const std::vector<std::string> names = model.spec.ParameterNames();
    nlohmann::ordered_json parameters, errors;
    for (std::size_t i = 0; i < names.size(); ++i) {
      parameters[names[i]] = model.parameters[i];
      errors[names[i]] = OptionalNumber(ErrorOf(fit.process->fit, i));
    }
    body["parameters"] = parameters;
    body["standard_errors"] = errors;
    if (fit.process->fit.uncertainty) body["ci95"] = IntervalsJson(fit.process->fit, names);
    body["uncertainty"] = UncertaintyJson(fit.process->fit);
    const TransferFunction g = model.ToTransferFunction();
    body["numerator"] = g.numerator;
    body["denominator"] = g.denominator;
    body["delay_s"] = model.delay_s();
    body["poles_rad_s"] = PolesJson(g.Poles());
    body["converged"] = fit.process->fit.summary.IsSolutionUsable();
  } else {
    body["a"] = fit.arx->a;
    body["b"] = fit.arx->b;
    body["constant"] = fit.arx->constant;
    body["nk"] = fit.arx->orders.nk;
    body["delay_s"] = fit.arx->orders.nk * ts_s;
    body["standard_errors"] = fit.arx->standard_errors;
    body["poles_z"] = PolesJson(fit.arx->Poles());
    body["one_step_rms"] = fit.arx->one_step_rms;
  }
  body["estimation"] = {{"samples", fit.estimation_samples},
                        {"fit_pct", fit.estimation.fit_pct},
                        {"rms", fit.estimation.rms},
                        {"residual_white", fit.estimation.residual_white}};
  body["estimation"]["records"] = RecordFitsJson(fit.estimation_records, fit.process ? &fit.process->fit : nullptr);
  const auto correlogram = [](const Correlogram& c) {
    return nlohmann::ordered_json{
        {"lags", c.lags}, {"values", c.values}, {"bound_99", c.bound_99}, {"failing_lags", c.failing_lags}};
  };
  body["residuals"] = {{"samples", fit.residuals.samples},
                       {"whiteness", correlogram(fit.residuals.whiteness)},
                       {"cross_correlation", correlogram(fit.residuals.cross_correlation)}};
  if (fit.validation) {
    body["validation"] = {{"source", fit.validation_source},
                          {"samples", fit.validation_samples},
                          {"fit_pct", fit.validation->fit_pct},
                          {"rms", fit.validation->rms}};
    body["validation"]["records"] = RecordFitsJson(fit.validation_records, nullptr);
  }
  return body;
}

Expected<MainStageModel> ReadMainStage(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "main-stage", 1);
  if (!document) return std::unexpected(document.error());
  MainStageModel model;
  const struct {
    const char* key;
    double* value;
  } fields[] = {{"m_kg", &model.m_kg},
                {"beta_Ns_per_m", &model.beta_Ns_per_m},
                {"k_N_per_m", &model.k_N_per_m},
                {"pilot_area_m2", &model.pilot_area_m2}};
  for (const auto& field : fields) {
    const std::optional<double> value = Number(*document, field.key);
    if (!value) return BadInput(path + ": expected the number " + field.key);
    *field.value = *value;
  }
  if (document->contains("temperature_factor")) {
    const nlohmann::ordered_json& f = (*document)["temperature_factor"];
    const std::optional<double> c2 = Number(f, "c2_per_degC2"), c1 = Number(f, "c1_per_degC"), c0 = Number(f, "c0"),
                                low = Number(f, "valid_min_degC"), high = Number(f, "valid_max_degC");
    if (!c2 || !c1 || !c0 || !low || !high) {
      return BadInput(path +
                      ": temperature_factor needs c2_per_degC2, c1_per_degC, c0, valid_min_degC, valid_max_degC");
    }
    model.temperature_factor = TemperatureFactor{*c2, *c1, *c0, *low, *high};
  }
  model.spool_limit_m = Number(*document, "spool_limit_m").value_or(0.0);  // null or absent: unknown
  return model;
}

Expected<std::optional<double>> ReadCommandSaturation(const std::string& path, std::string& note) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "primary-stage", 1);
  if (!document) return std::unexpected(document.error());
  const std::optional<double> saturation = Number(*document, "saturation_V");
  if (saturation && !(*saturation > 0.0)) return BadInput(path + ": saturation_V: expected a positive voltage");
  note = document->contains("saturation_note") && (*document)["saturation_note"].is_string()
             ? (*document)["saturation_note"].get<std::string>()
             : "no saturation_V";
  return saturation;
}

Expected<PrimaryStageModel> ReadPrimaryStage(const std::string& path, bool need_dynamics) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "primary-stage", 1);
  if (!document) return std::unexpected(document.error());
  const nlohmann::ordered_json& law =
      document->contains("gain_law") ? (*document)["gain_law"] : nlohmann::ordered_json();
  const std::optional<double> a = Number(law, "slope_per_V"), b = Number(law, "offset_Pa_per_V");
  // A law not separable (one supply setting) holds K_p at that pressure: a = 0, b = K_p there.
  const bool not_separable =
      law.is_object() && law.contains("separable") && law["separable"].is_boolean() && !law["separable"].get<bool>();
  const std::optional<double> one_gain = not_separable ? Number(law, "gain_Pa_per_V") : std::nullopt;
  if (!(a && b) && !one_gain) {
    return BadInput(path +
                    ": expected gain_law.slope_per_V and gain_law.offset_Pa_per_V numbers "
                    "(or gain_law.gain_Pa_per_V of a law not separable)");
  }
  PrimaryStageModel model;
  model.slope_per_V = one_gain ? 0.0 : *a;
  model.offset_Pa_per_V = one_gain ? *one_gain : *b;
  model.linear_range_V = Number(*document, "linear_range_V").value_or(0.0);
  model.delay_s = Number(*document, "delay_s").value_or(0.0);
  if (document->contains("supply_range_Pa") && (*document)["supply_range_Pa"].size() == 2) {
    model.supply_min_Pa = (*document)["supply_range_Pa"][0].get<double>();
    model.supply_max_Pa = (*document)["supply_range_Pa"][1].get<double>();
  }
  const std::optional<double> tau = Number(*document, "tau_s");
  if (need_dynamics && !(tau && *tau > 0.0)) {
    return BadInput(path +
                    ": expected tau_s (a primary-stage step fit, sysid step --stage primary); "
                    "a static fit has no dynamics");
  }
  model.tau_s = tau.value_or(0.0);
  return model;
}

nlohmann::ordered_json UncertaintyJson(const Identifiability& identifiability,
                                       const std::optional<ParameterCovariance>& uncertainty) {
  nlohmann::ordered_json json;
  json["method"] =
      "whitened Gauss-Newton covariance of the scaled Jacobian; variance inflated for residual "
      "autocorrelation (effective sample size); 95 % intervals +- t(0.975, dof) SE";
  json["identifiable"] = identifiability.identifiable;
  json["singular_values"] = identifiability.singular_values;
  json["weakest_direction"] = identifiability.unidentifiable;
  if (uncertainty) {
    json["samples"] = uncertainty->samples;
    json["variance_inflation"] = uncertainty->variance_inflation;
    json["effective_samples"] = uncertainty->effective_samples;
    json["dof"] = uncertainty->dof;
  }
  return json;
}

nlohmann::ordered_json ValidationJson(const std::vector<ValidationRun>& runs, const char* rms_name) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ValidationRun& run : runs) {
    list.push_back({{"file", run.record.name}, {"fit_pct", run.quality.fit_pct}, {rms_name, run.quality.rms}});
  }
  return list;
}

}  // namespace valvemap

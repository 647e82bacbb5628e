#include "sysid/step_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "log/csv_reader.h"
#include "stage/fit_figures.h"
#include "stage/main_step_fit.h"
#include "stage/primary_step_fit.h"
#include "stage/stage_documents.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kTool = "sysid step";

using sysid::Format;

Expected<MainsRemovalOptions> ParseMains(const std::string& text, bool& remove) {
  MainsRemovalOptions mains;
  remove = text != "off";
  if (text == "auto" || text == "off") return mains;
  if (text == "50" || text == "60") {
    mains.frequency_Hz = std::stod(text);
    return mains;
  }
  return UsageError("--mains " + text + ": expected auto, 50, 60 or off");
}

Expected<std::map<std::string, double>> ParseFixed(const std::vector<std::string>& items) {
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

std::string ValidationTable(const std::vector<ValidationRun>& runs, const std::string& unit) {
  std::ostringstream table;
  for (const ValidationRun& run : runs) {
    table << "  validation " << run.record.name << ": fit " << Format(run.quality.fit_pct, "%", 4) << ", RMS "
          << Format(run.quality.rms, unit, 3) << "\n";
  }
  return table.str();
}

nlohmann::ordered_json ValidationJson(const std::vector<ValidationRun>& runs, const char* rms_name) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const ValidationRun& run : runs) {
    list.push_back({{"file", run.record.name}, {"fit_pct", run.quality.fit_pct}, {rms_name, run.quality.rms}});
  }
  return list;
}

Expected<void> Plot(const StepCommandOptions& options, const std::string& prefix, const std::vector<ResponseRecord>& records,
                    const ResponseFit& fit, const std::vector<ValidationRun>& validation, const OutputAxis& axis) {
  if (options.plot_dir.empty()) return {};
  std::vector<ResponseRecord> shown = records;
  std::vector<std::vector<double>> curves = fit.simulated;
  for (const ValidationRun& run : validation) {
    shown.push_back(run.record);
    shown.back().name = std::filesystem::path(run.record.name).stem().string() + "-validation";
    curves.push_back(run.simulated);
  }
  Expected<std::vector<std::string>> paths =
      WriteFitFigures(options.plot_dir, prefix, shown, curves, axis, fit.simulated_half_width_95);
  if (!paths) return std::unexpected(paths.error());
  return {};
}

nlohmann::json ProvenanceOptions(const StepCommandOptions& options) {
  return {{"stage", options.stage},          {"input", options.input},
          {"output", options.output},        {"free_gain", options.free_gain},
          {"delay", options.delay},          {"mains", options.mains},
          {"gain_law", options.gain_law_path}, {"primary", options.primary_path},
          {"main", options.main_path},       {"fix", options.fix},
          {"pilot_area_m2", options.pilot_area_m2}, {"motion_threshold_m", options.motion_threshold_m},
          {"supply_range_pa", options.supply_range_Pa}, {"temperature_range_degc", options.temperature_range_degC},
          {"corner_kt", options.corner_k_t}, {"validate", options.validate}, {"travel", options.travel},
          {"min_fit_pct", options.min_fit_pct}, {"ingest", options.ingest.ToJson()}};
}

std::vector<std::string> Inputs(const StepCommandOptions& options) {
  std::vector<std::string> inputs = options.files;
  inputs.insert(inputs.end(), options.validate.begin(), options.validate.end());
  inputs.insert(inputs.end(), options.travel.begin(), options.travel.end());
  for (const std::string* path : {&options.gain_law_path, &options.primary_path, &options.main_path}) {
    if (!path->empty()) inputs.push_back(*path);
  }
  return inputs;
}

int RunPrimary(const StepCommandOptions& options, std::ostream& out) {
  PrimaryStepOptions fit_options;
  fit_options.free_gain = options.free_gain;
  fit_options.delay = options.delay;
  Expected<MainsRemovalOptions> mains = ParseMains(options.mains.empty() ? "auto" : options.mains, fit_options.remove_mains);
  if (!mains) return cli::ReportError(kTool, mains.error());
  fit_options.mains = *mains;
  if (!options.gain_law_path.empty()) {
    Expected<PrimaryStageModel> law = ReadPrimaryStage(options.gain_law_path, false);
    if (!law) return cli::ReportError(kTool, law.error());
    fit_options.gain_law = *law;
  }
  // Without --output: the pilot dP column, else (ports blocked, the pilot chambers logged as
  // p1 and p2) the dp the reader derives as p1 - p2.
  RecordColumns columns{options.input.empty() ? "v" : options.input,
                        options.output.empty() ? "dp_pilot" : options.output, std::nullopt};
  if (options.output.empty()) columns.output_fallback = std::string(kDerivedDpHeader);
  Expected<std::vector<StageRecord>> runs = sysid::ReadStageRecords(kTool, options.files, options.ingest, columns, std::cerr);
  if (!runs) return cli::ReportError(kTool, runs.error());
  Expected<std::vector<StageRecord>> others = sysid::ReadStageRecords(kTool, options.validate, options.ingest, columns, std::cerr);
  if (!others) return cli::ReportError(kTool, others.error());
  for (const std::vector<StageRecord>* records : {&*runs, &*others}) {
    for (const StageRecord& record : *records) {
      if (record.output_from_fallback) {
        std::cerr << kTool << ": " << record.name
                  << ": no dp_pilot column; the primary-stage dP is taken as dp = p1 - p2\n";
      }
    }
  }
  Expected<PrimaryStepFit> fit = FitPrimaryStep(*runs, fit_options);
  if (!fit) return cli::ReportError(kTool, fit.error());
  if (const std::optional<Error> undetermined = sysid::Undetermined(fit->fit)) return cli::ReportError(kTool, *undetermined);
  Expected<std::vector<ValidationRun>> validation = ValidatePrimaryStep(fit->model, *others, fit_options);
  if (!validation) return cli::ReportError(kTool, validation.error());
  if (Expected<void> plotted = Plot(options, "primary-step", fit->records, fit->fit, *validation,
                                    {"primary-stage dP", "MPa", 1e-6});
      !plotted) {
    return cli::ReportError(kTool, plotted.error());
  }

  std::ostringstream table;
  const PrimaryStageModel& m = fit->model;
  table << kTool << " --stage primary: dP/V = K_p / (tau s + 1), K_p = a Ps + b (eqs 2.17, 2.19), " << runs->size()
        << " runs\n";
  const bool held = !options.gain_law_path.empty();
  for (std::size_t i = 0; i < fit->parameter_names.size(); ++i) {
    const double value = fit->fit.parameters[i];
    table << "  " << fit->parameter_names[i] << " = ";
    if (held && i <= 1) {
      table << Format(value, "") << " (held from --gain-law)";
    } else {
      table << sysid::ParameterWithInterval(fit->fit, i, "");
    }
    table << "\n";
  }
  if (held) {
    table << "  gain law (held): a = " << Format(m.slope_per_V, "1/V") << ", b = " << Format(m.offset_Pa_per_V, "Pa/V") << "\n";
  } else {
    table << "  " << sysid::GainLawLine(fit->gain_law);
  }
  table << sysid::UncertaintyLine(fit->fit);
  table << "  tau = " << Format(m.tau_s, "s") << " (pole " << Format(-1.0 / m.tau_s, "rad/s") << "), dead time "
        << Format(m.delay_s, "s") << "\n";
  for (std::size_t r = 0; r < fit->records.size(); ++r) {
    table << "  run " << fit->records[r].name << ": Ps " << Format(fit->supply_Pa[r] * 1e-6, "MPa") << ", fit "
          << Format(fit->fit.per_run[r].fit_pct, "%", 4) << ", RMS " << Format(fit->fit.per_run[r].rms, "Pa", 3);
    if (r < fit->mains.size()) {
      table << ", mains " << Format(fit->mains[r].frequency_Hz, "Hz") << " "
            << Format(fit->mains[r].amplitudes.empty() ? 0.0 : fit->mains[r].amplitudes[0], "Pa", 3) << " removed";
    }
    table << "\n";
  }
  table << "  overall fit " << Format(fit->fit.overall.fit_pct, "%", 4) << " (simulation, not one-step prediction), "
        << "residual " << (fit->fit.overall.residual_white ? "white" : "not white") << " (max |r_k| "
        << Format(fit->fit.overall.max_autocorrelation, "", 2) << ")\n";
  table << ValidationTable(*validation, "Pa");
  nlohmann::ordered_json body = PrimaryStepBody(*fit);
  if (!validation->empty()) body["validation"] = ValidationJson(*validation, "rms_Pa");
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("primary-stage", kTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kTool, document.error());
  return sysid::DeliverChecked(kTool, options.output_options, *document, table.str(), out, fit->fit.overall.fit_pct,
                               options.min_fit_pct, fit->fit.summary.IsSolutionUsable());
}

struct MainResult {
  MainStepOptions options;
  MainStepFit fit;
  std::vector<ValidationRun> validation;
  std::string table;
};

Expected<MainResult> FitMain(const StepCommandOptions& options, bool need_primary) {
  MainResult result;
  Expected<std::map<std::string, double>> fixed = ParseFixed(options.fix);
  if (!fixed) return std::unexpected(fixed.error());
  result.options.fixed = *fixed;
  result.options.pilot_area_m2 = options.pilot_area_m2 > 0.0 ? options.pilot_area_m2 : thesis::kPilotArea_m2;
  result.options.motion_threshold_m = options.motion_threshold_m;
  if (!options.primary_path.empty()) {
    Expected<PrimaryStageModel> primary = ReadPrimaryStage(options.primary_path, true);
    if (!primary) return std::unexpected(primary.error());
    result.options.primary = *primary;
  } else if (need_primary) {
    return UsageError("--stage valve needs --primary primary.json (a sysid step --stage primary document)");
  }
  const RecordColumns columns{options.input.empty() ? (result.options.primary ? "v" : "dp_pilot") : options.input,
                              options.output.empty() ? "x" : options.output, std::nullopt};
  Expected<std::vector<StageRecord>> runs = sysid::ReadStageRecords(kTool, options.files, options.ingest, columns, std::cerr);
  if (!runs) return std::unexpected(runs.error());
  Expected<std::vector<StageRecord>> others = sysid::ReadStageRecords(kTool, options.validate, options.ingest, columns, std::cerr);
  if (!others) return std::unexpected(others.error());
  Expected<MainStepFit> fit = FitMainStep(*runs, result.options);
  if (!fit) return std::unexpected(fit.error());
  if (const std::optional<Error> undetermined = sysid::Undetermined(fit->fit)) return std::unexpected(*undetermined);
  result.fit = std::move(*fit);
  Expected<std::vector<ValidationRun>> validation = ValidateMainStep(result.fit.model, *others, result.options);
  if (!validation) return std::unexpected(validation.error());
  result.validation = std::move(*validation);
  // The travel limit from every run (the fitted ones settle inside the travel and are passed over).
  Expected<std::vector<StageRecord>> travel = sysid::ReadStageRecords(kTool, options.travel, options.ingest, columns, std::cerr);
  if (!travel) return std::unexpected(travel.error());
  travel->insert(travel->end(), runs->begin(), runs->end());
  result.fit.spool_travel = EstimateSpoolTravel(*travel);
  result.fit.model.spool_limit_m = result.fit.spool_travel.value.value_or(0.0);
  if (Expected<void> plotted = Plot(options, "main-step", result.fit.records, result.fit.fit, result.validation,
                                    {"spool position x", "mm", 1e3});
      !plotted) {
    return std::unexpected(plotted.error());
  }

  std::ostringstream table;
  const MainStageModel& m = result.fit.model;
  table << kTool << ": m x'' + beta x' + k x = A_p dP (eq 2.34), input "
        << (result.options.primary ? "command voltage through the primary stage" : "measured dP") << ", "
        << result.fit.records.size() << " runs fitted\n";
  const char* units[] = {"kg", "N s/m", "N/m"};
  for (std::size_t i = 0; i < result.fit.parameter_names.size(); ++i) {
    const std::string unit = i < 3 ? units[i] : "";
    table << "  " << result.fit.parameter_names[i] << " = "
          << (i < 3 && result.options.fixed.contains(result.fit.parameter_names[i])
                  ? Format(result.fit.fit.parameters[i], unit) + " (fixed)"
                  : sysid::ParameterWithInterval(result.fit.fit, i, unit))
          << "\n";
  }
  table << sysid::UncertaintyLine(result.fit.fit);
  table << "  A_p = " << Format(m.pilot_area_m2, "m^2") << "; poles";
  for (const auto& p : m.Poles()) table << " " << Format(p.real(), "") << (p.imag() != 0.0 ? "(complex)" : "");
  table << " rad/s; dominant " << Format(m.DominantPole_rad_s(), "rad/s") << " (tau " << Format(-1.0 / m.DominantPole_rad_s(), "s") << ")\n";
  if (m.temperature_factor) {
    const TemperatureFactor& f = *m.temperature_factor;
    table << "  K_T(T) = " << sysid::Polynomial({f.c2_per_degC2, f.c1_per_degC, f.c0}, "T")
          << " (T in degC, eq 2.28 form), valid only for " << Format(f.min_degC, "degC") << " .. "
          << Format(f.max_degC, "degC") << "\n";
  }
  for (const NoMotionRun& run : result.fit.no_motion) {
    table << "  no motion: " << run.name << " (command force " << Format(run.command_force_N, "N", 3) << ")\n";
  }
  table << "  spool travel: " << (result.fit.spool_travel.value ? "|x| <= " + Format(*result.fit.spool_travel.value * 1e3, "mm", 4) + " +- " +
                                         Format(*result.fit.spool_travel.standard_error * 1e3, "mm", 2) + " (end stop held)"
                                   : result.fit.spool_travel.note) << "\n";
  if (m.stiction_force_N) table << "  stiction: no motion up to a command force of " << Format(*m.stiction_force_N, "N", 3) << "\n";
  for (std::size_t r = 0; r < result.fit.records.size(); ++r) {
    table << "  run " << result.fit.records[r].name;
    if (r < result.fit.temperatures_degC.size()) table << " at " << Format(result.fit.temperatures_degC[r], "degC", 4);
    table << ": fit " << Format(result.fit.fit.per_run[r].fit_pct, "%", 4) << ", RMS "
          << Format(result.fit.fit.per_run[r].rms * 1e6, "um", 3) << "\n";
  }
  table << "  overall fit " << Format(result.fit.fit.overall.fit_pct, "%", 4) << " (simulation, not one-step prediction), residual "
        << (result.fit.fit.overall.residual_white ? "white" : "not white") << "\n";
  table << ValidationTable(result.validation, "m");
  result.table = table.str();
  return result;
}

int RunMain(const StepCommandOptions& options, std::ostream& out) {
  Expected<MainResult> result = FitMain(options, false);
  if (!result) return cli::ReportError(kTool, result.error());
  nlohmann::ordered_json body = MainStageBody(result->fit, result->options);
  if (!result->validation.empty()) body["validation"] = ValidationJson(result->validation, "rms_m");
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("main-stage", kTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kTool, document.error());
  return sysid::DeliverChecked(kTool, options.output_options, *document, result->table, out,
                               result->fit.fit.overall.fit_pct, options.min_fit_pct, result->fit.fit.summary.IsSolutionUsable());
}

Expected<std::pair<double, double>> Range(const std::vector<double>& values, const char* flag) {
  if (values.size() != 2 || values[0] > values[1]) return UsageError(std::string(flag) + ": expected MIN,MAX with MIN <= MAX");
  return std::pair{values[0], values[1]};
}

int RunValve(const StepCommandOptions& options, std::ostream& out) {
  ValvePlant plant;
  std::optional<MainResult> fitted;
  std::vector<double> run_supplies, run_temperatures;
  if (options.files.empty()) {
    if (options.primary_path.empty() || options.main_path.empty()) {
      return cli::ReportError(kTool, {Error::Kind::kUsage, "--stage valve needs step recordings and --primary, "
                                                           "or --primary and --main documents"});
    }
    Expected<PrimaryStageModel> primary = ReadPrimaryStage(options.primary_path, true);
    if (!primary) return cli::ReportError(kTool, primary.error());
    Expected<MainStageModel> main = ReadMainStage(options.main_path);
    if (!main) return cli::ReportError(kTool, main.error());
    plant = {*primary, *main};
  } else {
    Expected<MainResult> result = FitMain(options, true);
    if (!result) return cli::ReportError(kTool, result.error());
    fitted = std::move(*result);
    plant = {*fitted->options.primary, fitted->fit.model};
    run_temperatures = fitted->fit.temperatures_degC;
  }
  // Default range: the tested supply pressures of the primary stage and the tested temperatures.
  OperatingRange range{plant.primary.supply_min_Pa, plant.primary.supply_max_Pa, 0.0, 0.0, {}, {}};
  if (plant.main.temperature_factor) {
    range.temperature_min_degC = plant.main.temperature_factor->min_degC;
    range.temperature_max_degC = plant.main.temperature_factor->max_degC;
  } else if (!run_temperatures.empty()) {
    range.temperature_min_degC = *std::min_element(run_temperatures.begin(), run_temperatures.end());
    range.temperature_max_degC = *std::max_element(run_temperatures.begin(), run_temperatures.end());
  }
  if (!options.supply_range_Pa.empty()) {
    Expected<std::pair<double, double>> supply = Range(options.supply_range_Pa, "--supply-range-pa");
    if (!supply) return cli::ReportError(kTool, supply.error());
    std::tie(range.supply_min_Pa, range.supply_max_Pa) = *supply;
  }
  if (!options.temperature_range_degC.empty()) {
    Expected<std::pair<double, double>> temperature = Range(options.temperature_range_degC, "--temperature-range-degc");
    if (!temperature) return cli::ReportError(kTool, temperature.error());
    std::tie(range.temperature_min_degC, range.temperature_max_degC) = *temperature;
  }
  if (!options.corner_k_t.empty()) {
    if (options.corner_k_t.size() != 2) return cli::ReportError(kTool, {Error::Kind::kUsage, "--corner-kt: expected HIGH,LOW"});
    range.high_temperature_factor = options.corner_k_t[0];
    range.low_temperature_factor = options.corner_k_t[1];
  }
  Expected<std::vector<CornerPlant>> corners = CornerPlants(plant, range);
  if (!corners) return cli::ReportError(kTool, corners.error());

  std::ostringstream table;
  if (fitted) table << fitted->table;
  table << kTool << " --stage valve: X/V = K_T K_p(Ps) A_p / ((tau_p s + 1)(m s^2 + beta s + k)) (eq 2.36)\n";
  for (const CornerPlant& corner : *corners) {
    table << "  " << corner.name << " corner (Ps " << Format(corner.supply_Pa * 1e-6, "MPa") << ", "
          << Format(corner.temperature_degC, "degC") << ", K_T " << Format(corner.temperature_factor, "", 4) << "): G = "
          << Format(corner.g.numerator[0], "") << " / (" << sysid::Polynomial(corner.g.denominator, "s") << ") m/V\n";
  }
  nlohmann::ordered_json body = ValvePlantBody(plant, range, *corners);
  if (fitted) {
    body["main_stage_fit"] = MainStageBody(fitted->fit, fitted->options);
    if (!fitted->validation.empty()) body["validation"] = ValidationJson(fitted->validation, "rms_m");
  }
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("valve-plant", kTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kTool, document.error());
  return sysid::DeliverChecked(kTool, options.output_options, *document, table.str(), out,
                               fitted ? fitted->fit.fit.overall.fit_pct : 100.0, fitted ? options.min_fit_pct : 0.0,
                               fitted ? fitted->fit.fit.summary.IsSolutionUsable() : true);
}

}  // namespace

int RunStep(const StepCommandOptions& options, std::ostream& out) {
  if (options.stage == "primary" || options.stage == "main") {
    if (options.files.empty()) return cli::ReportError(kTool, {Error::Kind::kUsage, "no step recordings given"});
    return options.stage == "primary" ? RunPrimary(options, out) : RunMain(options, out);
  }
  if (options.stage == "valve") return RunValve(options, out);
  return cli::ReportError(kTool, {Error::Kind::kUsage, "--stage " + options.stage + ": expected primary, main or valve"});
}

cli::Runner SetupStepCommand(CLI::App& tool) {
  auto options = std::make_shared<StepCommandOptions>();
  CLI::App* command = tool.add_subcommand("step", "Fit stage dynamics to step tests (primary eq 2.19, main eq 2.34, valve eq 2.36)");
  command->add_option("files", options->files, "Step recordings (CSV, MAT or HDF5)");
  command->add_option("--stage", options->stage, "primary, main or valve")->capture_default_str();
  command->add_option("--input", options->input, "Input column (default: v for primary and voltage input, dp_pilot for main)");
  command->add_option("--output", options->output, "Output column (default: dp_pilot for primary, or dp = p1 - p2 where it has no dp_pilot but p1 and p2; x for main and valve)");
  command->add_flag("--free-gain", options->free_gain, "Primary: K_p free per run instead of a Ps + b (a, b through the gains when the runs span two supply settings)");
  command->add_flag("--delay", options->delay, "Primary: fit a dead time");
  command->add_option("--mains", options->mains, "Mains removal: auto, 50, 60 or off (default auto for primary, off otherwise)");
  command->add_option("--gain-law", options->gain_law_path, "Primary: hold a, b from this primary-stage document (static fit)");
  command->add_option("--primary", options->primary_path, "Primary-stage document (step fit): main/valve input is the voltage");
  command->add_option("--main", options->main_path, "Valve without recordings: main-stage document");
  command->add_option("--fix", options->fix, "Hold a main-stage parameter, NAME=VALUE in SI (m, beta, k). Repeatable")
      ->allow_extra_args(false);
  command->add_option("--pilot-area-m2", options->pilot_area_m2, "Pilot area A_p [m^2] (default: the thesis's A_p, stage/thesis_parameters.h)");
  command->add_option("--motion-threshold-m", options->motion_threshold_m, "Spool range below which a run did not move [m]")
      ->capture_default_str();
  command->add_option("--supply-range-pa", options->supply_range_Pa, "Valve corners: MIN,MAX supply pressure [Pa]")->delimiter(',');
  command->add_option("--temperature-range-degc", options->temperature_range_degC, "Valve corners: MIN,MAX [degC]")->delimiter(',');
  command->add_option("--corner-kt", options->corner_k_t, "Valve corners: K_T at HIGH,LOW (overrides the fitted K_T)")->delimiter(',');
  command->add_option("--travel", options->travel, "Main: runs driven into the spool end stop, for the travel limit only. Repeatable")
      ->allow_extra_args(false);
  command->add_option("--validate", options->validate, "Recordings not used for fitting: report their fit %")->allow_extra_args(false);
  command->add_option("--min-fit", options->min_fit_pct, "Failed check (exit 1) below this overall fit % [%]")->capture_default_str();
  command->add_option("--plot", options->plot_dir, "Write measured vs model figures (PNG) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunStep(*options, std::cout); };
}

}  // namespace valvemap

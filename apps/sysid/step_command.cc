#include "sysid/step_command.h"

#include <iostream>
#include <memory>
#include <sstream>

#include "log/csv_reader.h"
#include "stage/fit_figures.h"
#include "stage/main_step_fit.h"
#include "stage/primary_step_fit.h"
#include "stage/stage_documents.h"
#include "stage/stage_report.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kStepTool = "sysid step";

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

nlohmann::json ProvenanceOptions(const StepCommandOptions& options) {
  return {{"stage", options.stage},
          {"input", options.input},
          {"output", options.output},
          {"free_gain", options.free_gain},
          {"delay", options.delay},
          {"mains", options.mains},
          {"gain_law", options.gain_law_path},
          {"primary", options.primary_path},
          {"main", options.main_path},
          {"fix", options.fix},
          {"pilot_area_m2", options.pilot_area_m2},
          {"motion_threshold_m", options.motion_threshold_m},
          {"supply_range_pa", options.supply_range_Pa},
          {"temperature_range_degc", options.temperature_range_degC},
          {"corner_kt", options.corner_k_t},
          {"validate", options.validate},
          {"travel", options.travel},
          {"min_fit_pct", options.min_fit_pct},
          {"ingest", options.ingest.ToJson()}};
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
  Expected<MainsRemovalOptions> mains =
      ParseMains(options.mains.empty() ? "auto" : options.mains, fit_options.remove_mains);
  if (!mains) return cli::ReportError(kStepTool, mains.error());
  fit_options.mains = *mains;
  if (!options.gain_law_path.empty()) {
    Expected<PrimaryStageModel> law = ReadPrimaryStage(options.gain_law_path, false);
    if (!law) return cli::ReportError(kStepTool, law.error());
    fit_options.gain_law = *law;
  }
  // Without --output: the pilot dP column, else (ports blocked, the pilot chambers logged as
  // p1 and p2) the dp the reader derives as p1 - p2.
  RecordColumns columns{options.input.empty() ? "v" : options.input,
                        options.output.empty() ? "dp_pilot" : options.output, std::nullopt};
  if (options.output.empty()) columns.output_fallback = std::string(kDerivedDpHeader);
  Expected<std::vector<StageRecord>> runs =
      sysid::ReadStageRecords(kStepTool, options.files, options.ingest, columns, std::cerr);
  if (!runs) return cli::ReportError(kStepTool, runs.error());
  Expected<std::vector<StageRecord>> others =
      sysid::ReadStageRecords(kStepTool, options.validate, options.ingest, columns, std::cerr);
  if (!others) return cli::ReportError(kStepTool, others.error());
  for (const std::vector<StageRecord>* records : {&*runs, &*others}) {
    for (const StageRecord& record : *records) {
      if (record.output_from_fallback) {
        std::cerr << kStepTool << ": " << record.name
                  << ": no dp_pilot column; the primary-stage dP is taken as dp = p1 - p2\n";
      }
    }
  }
  Expected<PrimaryStepFit> fit = FitPrimaryStep(*runs, fit_options);
  if (!fit) return cli::ReportError(kStepTool, fit.error());
  if (const std::optional<Error> undetermined = sysid::Undetermined(fit->fit))
    return cli::ReportError(kStepTool, *undetermined);
  Expected<std::vector<ValidationRun>> validation = ValidatePrimaryStep(fit->model, *others, fit_options);
  if (!validation) return cli::ReportError(kStepTool, validation.error());
  if (Expected<void> plotted = WriteStepFitFigures(options.plot_dir, "primary-step", fit->records, fit->fit,
                                                   *validation, {"primary-stage dP", "MPa", 1e-6});
      !plotted) {
    return cli::ReportError(kStepTool, plotted.error());
  }

  const std::string table =
      stage::PrimaryStepTable(kStepTool, *fit, runs->size(), !options.gain_law_path.empty(), *validation);
  nlohmann::ordered_json body = PrimaryStepBody(*fit);
  if (!validation->empty()) body["validation"] = ValidationJson(*validation, "rms_Pa");
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("primary-stage", kStepTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kStepTool, document.error());
  return sysid::DeliverChecked(kStepTool, options.output_options, *document, table, out, fit->fit.overall.fit_pct,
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
  Expected<std::map<std::string, double>> fixed = ParseFixedParameters(options.fix);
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
  Expected<std::vector<StageRecord>> runs =
      sysid::ReadStageRecords(kStepTool, options.files, options.ingest, columns, std::cerr);
  if (!runs) return std::unexpected(runs.error());
  Expected<std::vector<StageRecord>> others =
      sysid::ReadStageRecords(kStepTool, options.validate, options.ingest, columns, std::cerr);
  if (!others) return std::unexpected(others.error());
  Expected<MainStepFit> fit = FitMainStep(*runs, result.options);
  if (!fit) return std::unexpected(fit.error());
  if (const std::optional<Error> undetermined = sysid::Undetermined(fit->fit)) return std::unexpected(*undetermined);
  result.fit = std::move(*fit);
  Expected<std::vector<ValidationRun>> validation = ValidateMainStep(result.fit.model, *others, result.options);
  if (!validation) return std::unexpected(validation.error());
  result.validation = std::move(*validation);
  // The travel limit from every run (the fitted ones settle inside the travel and are passed over).
  Expected<std::vector<StageRecord>> travel =
      sysid::ReadStageRecords(kStepTool, options.travel, options.ingest, columns, std::cerr);
  if (!travel) return std::unexpected(travel.error());
  travel->insert(travel->end(), runs->begin(), runs->end());
  result.fit.spool_travel = EstimateSpoolTravel(*travel);
  result.fit.model.spool_limit_m = result.fit.spool_travel.value.value_or(0.0);
  if (Expected<void> plotted = WriteStepFitFigures(options.plot_dir, "main-step", result.fit.records, result.fit.fit,
                                                   result.validation, {"spool position x", "mm", 1e3});
      !plotted) {
    return std::unexpected(plotted.error());
  }

  result.table = stage::MainStepTable(kStepTool, result.fit, result.options, result.validation);
  return result;
}

int RunMain(const StepCommandOptions& options, std::ostream& out) {
  Expected<MainResult> result = FitMain(options, false);
  if (!result) return cli::ReportError(kStepTool, result.error());
  nlohmann::ordered_json body = MainStageBody(result->fit, result->options);
  if (!result->validation.empty()) body["validation"] = ValidationJson(result->validation, "rms_m");
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("main-stage", kStepTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kStepTool, document.error());
  return sysid::DeliverChecked(kStepTool, options.output_options, *document, result->table, out,
                               result->fit.fit.overall.fit_pct, options.min_fit_pct,
                               result->fit.fit.summary.IsSolutionUsable());
}

int RunValve(const StepCommandOptions& options, std::ostream& out) {
  ValvePlant plant;
  std::optional<MainResult> fitted;
  std::vector<double> run_supplies, run_temperatures;
  if (options.files.empty()) {
    if (options.primary_path.empty() || options.main_path.empty()) {
      return cli::ReportError(kStepTool, {Error::Kind::kUsage,
                                          "--stage valve needs step recordings and --primary, "
                                          "or --primary and --main documents"});
    }
    Expected<PrimaryStageModel> primary = ReadPrimaryStage(options.primary_path, true);
    if (!primary) return cli::ReportError(kStepTool, primary.error());
    Expected<MainStageModel> main = ReadMainStage(options.main_path);
    if (!main) return cli::ReportError(kStepTool, main.error());
    plant = {*primary, *main};
  } else {
    Expected<MainResult> result = FitMain(options, true);
    if (!result) return cli::ReportError(kStepTool, result.error());
    fitted = std::move(*result);
    plant = {*fitted->options.primary, fitted->fit.model};
    run_temperatures = fitted->fit.temperatures_degC;
  }
  Expected<OperatingRange> range = CornerOperatingRange(
      plant, run_temperatures, {options.supply_range_Pa, options.temperature_range_degC, options.corner_k_t});
  if (!range) return cli::ReportError(kStepTool, range.error());
  Expected<std::vector<CornerPlant>> corners = CornerPlants(plant, *range);
  if (!corners) return cli::ReportError(kStepTool, corners.error());

  std::ostringstream table;
  if (fitted) table << fitted->table;
  table << stage::CornerPlantTable(kStepTool, *corners);
  nlohmann::ordered_json body = ValvePlantBody(plant, *range, *corners);
  if (fitted) {
    body["main_stage_fit"] = MainStageBody(fitted->fit, fitted->options);
    if (!fitted->validation.empty()) body["validation"] = ValidationJson(fitted->validation, "rms_m");
  }
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("valve-plant", kStepTool, Inputs(options), ProvenanceOptions(options), body);
  if (!document) return cli::ReportError(kStepTool, document.error());
  return sysid::DeliverChecked(kStepTool, options.output_options, *document, table.str(), out,
                               fitted ? fitted->fit.fit.overall.fit_pct : 100.0, fitted ? options.min_fit_pct : 0.0,
                               fitted ? fitted->fit.fit.summary.IsSolutionUsable() : true);
}

}  // namespace

int RunStep(const StepCommandOptions& options, std::ostream& out) {
  if (options.stage == "primary" || options.stage == "main") {
    if (options.files.empty()) return cli::ReportError(kStepTool, {Error::Kind::kUsage, "no step recordings given"});
    return options.stage == "primary" ? RunPrimary(options, out) : RunMain(options, out);
  }
  if (options.stage == "valve") return RunValve(options, out);
  return cli::ReportError(kStepTool,
                          {Error::Kind::kUsage, "--stage " + options.stage + ": expected primary, main or valve"});
}

cli::Runner SetupStepCommand(CLI::App& tool) {
  auto options = std::make_shared<StepCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("step", "Fit stage dynamics to step tests (primary eq 2.19, main eq 2.34, valve eq 2.36)");
  command->add_option("files", options->files, "Step recordings (CSV, MAT or HDF5)");
  command->add_option("--stage", options->stage, "primary, main or valve")->capture_default_str();
  command->add_option("--input", options->input,
                      "Input column (default: v for primary and voltage input, dp_pilot for main)");
  command->add_option("--output", options->output,
                      "Output column (default: dp_pilot for primary, or dp = p1 - p2 where it has no dp_pilot but p1 "
                      "and p2; x for main and valve)");
  command->add_flag(
      "--free-gain", options->free_gain,
      "Primary: K_p free per run instead of a Ps + b (a, b through the gains when the runs span two supply settings)");
  command->add_flag("--delay", options->delay, "Primary: fit a dead time");
  command->add_option("--mains", options->mains,
                      "Mains removal: auto, 50, 60 or off (default auto for primary, off otherwise)");
  command->add_option("--gain-law", options->gain_law_path,
                      "Primary: hold a, b from this primary-stage document (static fit)");
  command->add_option("--primary", options->primary_path,
                      "Primary-stage document (step fit): main/valve input is the voltage");
  command->add_option("--main", options->main_path, "Valve without recordings: main-stage document");
  command->add_option("--fix", options->fix, "Hold a main-stage parameter, NAME=VALUE in SI (m, beta, k). Repeatable")
      ->allow_extra_args(false);
  command->add_option("--pilot-area-m2", options->pilot_area_m2,
                      "Pilot area A_p [m^2] (default: the thesis's A_p, stage/thesis_parameters.h)");
  command
      ->add_option("--motion-threshold-m", options->motion_threshold_m,
                   "Spool range below which a run did not move [m]")
      ->capture_default_str();
  command->add_option("--supply-range-pa", options->supply_range_Pa, "Valve corners: MIN,MAX supply pressure [Pa]")
      ->delimiter(',');
  command->add_option("--temperature-range-degc", options->temperature_range_degC, "Valve corners: MIN,MAX [degC]")
      ->delimiter(',');
  command->add_option("--corner-kt", options->corner_k_t, "Valve corners: K_T at HIGH,LOW (overrides the fitted K_T)")
      ->delimiter(',');
  command
      ->add_option("--travel", options->travel,
                   "Main: runs driven into the spool end stop, for the travel limit only. Repeatable")
      ->allow_extra_args(false);
  command->add_option("--validate", options->validate, "Recordings not used for fitting: report their fit %")
      ->allow_extra_args(false);
  command->add_option("--min-fit", options->min_fit_pct, "Failed check (exit 1) below this overall fit % [%]")
      ->capture_default_str();
  command->add_option("--plot", options->plot_dir, "Write measured vs model figures (PNG) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunStep(*options, std::cout); };
}

}  // namespace valvemap

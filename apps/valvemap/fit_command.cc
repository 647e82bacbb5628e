#include "valvemap/fit_command.h"

#include <iostream>
#include <memory>

#include "base/provenance.h"
#include "orifice/fit_figures.h"
#include "orifice/fit_report.h"
#include "orifice/orifice_fit.h"
#include "orifice/orifice_model_file.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kTool = "valvemap fit";

nlohmann::json OptionsJson(const MapFitCommandOptions& o) {
  return {{"samples", o.samples},         {"branch", o.branch},
          {"weighting", o.weighting},     {"loss", o.loss},
          {"start", o.start_path},        {"uniform_weights", o.uniform_weights},
          {"window_x_tol_mm", o.window_x_tol_mm}, {"window_dp_tol_mpa", o.window_dp_tol_mpa},
          {"window_min_s", o.window_min_s}, {"spool_tol_mm", o.spool_tol_mm},
          {"ingest", o.ingest.ToJson()}};
}

Expected<std::pair<FlowPointOptions, OrificeFitOptions>> ToOptions(const MapFitCommandOptions& o) {
  FlowPointOptions points;
  OrificeFitOptions fit;
  points.samples = o.samples;
  if (!o.branch.empty()) {
    auto branch = OrificeBranchFromString(o.branch);
    if (!branch) return UsageError("--branch: " + branch.error().message);
    points.branch = *branch;
    fit.branch = *branch;
  }
  points.windows.x_tolerance_m = o.window_x_tol_mm * 1e-3;
  points.windows.dp_tolerance_Pa = o.window_dp_tol_mpa * 1e6;
  points.windows.min_duration_s = o.window_min_s;
  if (auto valid = points.windows.Validate(); !valid) return std::unexpected(valid.error());
  auto weighting = WeightingFromString(o.weighting);
  if (!weighting) return std::unexpected(weighting.error());
  fit.weighting = *weighting;
  auto loss = RobustLossFromString(o.loss);
  if (!loss) return std::unexpected(loss.error());
  fit.loss = *loss;
  fit.spread_weights = !o.uniform_weights;
  fit.spool_group_tolerance_m = o.spool_tol_mm * 1e-3;
  if (!o.start_path.empty()) {
    auto start = ReadOrificeModel(o.start_path);
    if (!start) return std::unexpected(start.error());
    fit.user_start = start->model.c;
    fit.user_start_name = "--start " + o.start_path;
  }
  if (auto valid = fit.Validate(); !valid) return std::unexpected(valid.error());
  return std::pair{points, fit};
}

}  // namespace

int RunMapFit(const MapFitCommandOptions& command, std::ostream& out) {
  auto options = ToOptions(command);
  if (!options) return cli::ReportError(kTool, options.error());
  auto& [point_options, fit_options] = *options;
  std::vector<Role> required = {Role::kSpool, Role::kFlow};
  if (!command.samples) required.push_back(Role::kTime);
  Expected<ReadOptions> read = command.ingest.ToReadOptions(required);
  if (!read) return cli::ReportError(kTool, read.error());
  Expected<std::vector<Recording>> recordings =
      cli::ReadRecordings(kTool, command.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kTool, recordings.error());

  FlowPoints points;
  std::vector<FlowPointSource> sources;
  for (const Recording& recording : *recordings) {
    std::vector<std::string> warnings;
    auto source = AppendFlowPoints(recording, point_options, &points, &warnings);
    for (const std::string& warning : warnings) std::cerr << kTool << ": warning: " << warning << "\n";
    if (!source) return cli::ReportError(kTool, source.error());
    sources.push_back(*source);
  }
  Expected<OrificeFit> fit = FitModifiedOrifice(points, fit_options);
  if (!fit) return cli::ReportError(kTool, fit.error());

  std::vector<std::string> inputs = command.runs;
  if (!command.start_path.empty()) inputs.push_back(command.start_path);
  Expected<nlohmann::json> provenance = MakeProvenance(kTool, inputs, OptionsJson(command));
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document = FitDocument(*fit, sources, command.samples);
  document["provenance"] = *provenance;

  if (!command.plot_dir.empty()) {
    if (auto written = WriteFitFigures(*fit, points, command.plot_dir); !written) {
      return cli::ReportError(kTool, written.error());
    }
  }
  const bool converged = fit->status == FitStatus::kConverged;
  cli::OutputOptions output = command.output;
  if (!converged) output.output_path.clear();  // never hand on a model that failed its check
  if (const int delivered =
          cli::Deliver(kTool, output, document, FitTable(*fit, sources, command.samples), out);
      delivered != 0) {
    return delivered;
  }
  if (!converged) {
    std::string message = ToString(fit->status) + ": " + fit->message;
    if (!command.output.output_path.empty()) message += "; " + command.output.output_path + " not written";
    return cli::ReportError(kTool, CheckFailed(message).error());
  }
  return static_cast<int>(ExitCode::kOk);
}

cli::Runner SetupMapFitCommand(CLI::App& tool) {
  auto options = std::make_shared<MapFitCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "fit", "Fit the modified orifice equation (thesis eq 3.8) to static-flow recordings: "
             "Nelder-Mead then Ceres, uncertainty, baselines");
  command->add_option("RUN", options->runs, "Static-flow recordings (CSV, MAT or HDF5)")->required();
  command->add_flag("--samples", options->samples,
                    "Fit every sample instead of the steady-window means");
  command->add_option("--branch", options->branch,
                      "Directional data: positive (x > 0), negative (x < 0 on |x|) or mirrored "
                      "(both on |x|); required when the data has x < 0");
  command->add_option("--weighting", options->weighting,
                      "relative (r = Q_model/Q - 1, default) or absolute (thesis eq 3.9)");
  command->add_option("--loss", options->loss, "Robust loss for meter spikes: none, huber, cauchy");
  command->add_option("--start", options->start_path, "Also start from this model document");
  command->add_flag("--uniform-weights", options->uniform_weights,
                    "Weight window means equally instead of by 1/(standard error)");
  command->add_option("--window-x-tol-mm", options->window_x_tol_mm,
                      "Steady window: spool tolerance [mm]")->capture_default_str();
  command->add_option("--window-dp-tol-mpa", options->window_dp_tol_mpa,
                      "Steady window: absolute dP tolerance [MPa] (also 3 % of dP)")
      ->capture_default_str();
  command->add_option("--window-min-s", options->window_min_s,
                      "Steady window: shortest hold averaged [s]")->capture_default_str();
  command->add_option("--spool-tol-mm", options->spool_tol_mm,
                      "Points closer in x are one spool position [mm]")->capture_default_str();
  command->add_option("--plot", options->plot_dir,
                      "Write fit_flow.png and fit_residuals.png into this folder");
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options]() { return RunMapFit(*options, std::cout); };
}

}  // namespace valvemap

#include "valvemap/fit_command.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "base/provenance.h"
#include "orifice/edge_deadzone.h"
#include "orifice/fit_figures.h"
#include "orifice/fit_report.h"
#include "orifice/flow_source.h"
#include "orifice/metering_edge.h"
#include "orifice/orifice_bootstrap.h"
#include "orifice/orifice_fit.h"
#include "orifice/orifice_model_file.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kFitTool = "valvemap fit";

nlohmann::json OptionsJson(const MapFitCommandOptions& o) {
  nlohmann::json options = {{"samples", o.samples},
                            {"branch", o.branch},
                            {"weighting", o.weighting},
                            {"loss", o.loss},
                            {"start", o.start_path},
                            {"uniform_weights", o.uniform_weights},
                            {"window_x_tol_mm", o.window_x_tol_mm},
                            {"window_dp_tol_mpa", o.window_dp_tol_mpa},
                            {"window_min_s", o.window_min_s},
                            {"spool_tol_mm", o.spool_tol_mm},
                            {"ingest", o.ingest.ToJson()},
                            {"flow_source", o.flow_source.ToJson()}};
  if (!o.fix.empty()) options["fix"] = o.fix;  // absent when unused: earlier documents unchanged
  if (!o.edge.empty()) options["edge"] = o.edge;
  if (o.held_spool) options["held_spool"] = true;  // absent when unused: earlier documents unchanged
  if (o.bootstrap) {                               // absent when unused: earlier documents unchanged
    options["bootstrap"] = *o.bootstrap;
    options["seed"] = o.seed.value_or(kDefaultBootstrapSeed);
  }
  return options;
}

// "--fix Ck=VALUE" values into held coefficients (SI).
Expected<HeldCoefficients> ParseFix(const std::vector<std::string>& fixes) {
  HeldCoefficients held;
  for (const std::string& fix : fixes) {
    const std::size_t equals = fix.find('=');
    const std::string name = fix.substr(0, equals);
    if (equals == std::string::npos || name.size() != 2 || name[0] != 'C' || name[1] < '1' || name[1] > '6') {
      return UsageError("--fix \"" + fix + "\": expected Ck=VALUE with k in 1..6, e.g. C2=0");
    }
    const std::string text = fix.substr(equals + 1);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(value)) {
      return UsageError("--fix \"" + fix + "\": expected a finite number (SI) after \"" + name + "=\"");
    }
    std::optional<double>& slot = held[static_cast<std::size_t>(name[1] - '1')];
    if (slot) return UsageError("--fix: " + name + " is held twice");
    slot = value;
  }
  return held;
}

// --edge: the edge's branch for the points and the model; a --branch that contradicts it is a
// usage error.
Expected<std::optional<MeteringEdge>> ApplyEdge(const MapFitCommandOptions& o, FlowPointOptions* points,
                                                OrificeFitOptions* fit) {
  if (o.edge.empty()) return std::nullopt;
  Expected<MeteringEdge> edge = MeteringEdgeFromString(o.edge);
  if (!edge) return UsageError("--edge: " + edge.error().message);
  const OrificeBranch branch = OpeningBranch(*edge);
  if (points->branch && *points->branch != branch) {
    return UsageError("--branch " + o.branch + " contradicts --edge " + o.edge + ", which opens at x " +
                      (branch == OrificeBranch::kPositive ? "> 0" : "< 0") + " (branch " + ToString(branch) +
                      "); give one of them");
  }
  points->branch = branch;
  fit->branch = branch;
  return *edge;
}

nlohmann::ordered_json EdgeJson(MeteringEdge edge) {
  return {{"name", ToString(edge)},
          {"flow", FlowPath(edge)},
          {"dp", PressureDropFormula(edge)},
          {"opens_at", OpeningBranch(edge) == OrificeBranch::kPositive ? "x > 0" : "x < 0"}};
}

Expected<std::pair<FlowPointOptions, OrificeFitOptions>> ToOptions(const MapFitCommandOptions& o) {
  FlowPointOptions points;
  OrificeFitOptions fit;
  points.samples = o.samples;
  if (o.held_spool && !o.samples) return UsageError("--held-spool: goes with --samples");
  if (o.bootstrap && *o.bootstrap < 1) {
    return UsageError("--bootstrap " + std::to_string(*o.bootstrap) + ": expected a number of replicates >= 1");
  }
  if (o.seed && !o.bootstrap) return UsageError("--seed: goes with --bootstrap");
  points.held_spool = o.held_spool;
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
  auto fixed = ParseFix(o.fix);
  if (!fixed) return std::unexpected(fixed.error());
  fit.fixed = *fixed;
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
  if (!options) return cli::ReportError(kFitTool, options.error());
  auto& [point_options, fit_options] = *options;
  Expected<std::optional<MeteringEdge>> edge = ApplyEdge(command, &point_options, &fit_options);
  if (!edge) return cli::ReportError(kFitTool, edge.error());
  std::vector<Role> required = {Role::kSpool, Role::kFlow};
  if (!command.samples) required.push_back(Role::kTime);
  Expected<ReadOptions> read = command.flow_source.ToReadOptions(command.ingest, required);
  if (!read) return cli::ReportError(kFitTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kFitTool, command.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kFitTool, recordings.error());
  // The inputs' SHA-256 for the provenance (about 20 ms for 21 MB of CSV) on a thread of its own
  // beside the fit; an unreadable input is still reported after the fit, as before.
  std::vector<std::string> inputs = command.runs;
  if (!command.start_path.empty()) inputs.push_back(command.start_path);
  std::optional<Expected<nlohmann::json>> provenance;
  std::jthread hashing([&] { provenance.emplace(MakeProvenance(kFitTool, inputs, OptionsJson(command))); });
  Expected<std::vector<DisplacementFlow>> flows = command.flow_source.Apply(kFitTool, &*recordings, *edge, std::cerr);
  if (!flows) return cli::ReportError(kFitTool, flows.error());
  if (command.flow_source.from_displacement()) {
    point_options.zero_flow_reason = "dropped from the flow from displacement";
  }

  FlowPoints points;
  std::vector<FlowPointSource> sources;
  std::size_t negated_flow_files = 0, against_edge = 0;
  for (Recording& recording : *recordings) {
    if (*edge) {
      Expected<EdgeFlowSign> sign = SelectMeteringEdge(**edge, &recording);
      if (!sign) return cli::ReportError(kFitTool, sign.error());
      negated_flow_files += sign->negated ? 1 : 0;
      against_edge += sign->against_edge;
    }
    std::vector<std::string> warnings;
    auto source = AppendFlowPoints(std::move(recording), point_options, &points, &warnings);  // cleared below
    for (const std::string& warning : warnings) std::cerr << kFitTool << ": warning: " << warning << "\n";
    if (!source) return cli::ReportError(kFitTool, source.error());
    sources.push_back(*source);
  }
  if (negated_flow_files > 0) {
    std::cerr << kFitTool << ": warning: " << negated_flow_files << " of " << recordings->size()
              << " files read the flow negative with " << FlowPath(**edge)
              << " open (a signed meter at the work port): the edge's flow is taken as -q there\n";
  }
  if (against_edge > 0) {
    std::cerr << kFitTool << ": warning: " << against_edge << " flow readings against the direction of "
              << FlowPath(**edge) << " with it open (meter spikes through zero, or a reversed flow) dropped "
              << "(counted above as Q = 0)\n";
  }
  // The points hold what the fit needs: the recordings' columns go before it (a third of the
  // peak memory on 1e6 samples).
  recordings->clear();
  recordings->shrink_to_fit();
  Expected<OrificeFit> fit = FitModifiedOrifice(points, fit_options);
  if (!fit) return cli::ReportError(kFitTool, fit.error());
  if (fit->resolution.kind != ResolutionKind::kNone) {
    std::cerr << kFitTool << ": warning: degenerate best optimum resolved (" << ToString(fit->resolution.kind) << ", "
              << fit->resolution.start << "): " << fit->resolution.reason << "\n";
  }
  const EdgeDeadzone deadzone = EstimateEdgeDeadzone(points, fit->groups);
  std::optional<OrificeBootstrap> bootstrap;
  if (command.bootstrap && fit->summary.IsSolutionUsable()) {
    Expected<OrificeBootstrap> run = BootstrapModifiedOrifice(
        points, fit_options, *fit,
        {static_cast<std::size_t>(*command.bootstrap), command.seed.value_or(kDefaultBootstrapSeed)});
    if (!run) return cli::ReportError(kFitTool, run.error());
    bootstrap = *run;
  }

  hashing.join();
  if (!*provenance) return cli::ReportError(kFitTool, provenance->error());
  nlohmann::ordered_json document = FitDocument(*fit, sources, command.samples);
  document["flow_source"] = FlowSourceJson(*flows);
  if (*edge) document["edge"] = EdgeJson(**edge);
  document["deadzone"] = DeadzoneJson(deadzone);
  if (bootstrap) document["bootstrap"] = BootstrapDocument(*bootstrap);
  document["provenance"] = **provenance;
  std::string table = FitTable(*fit, sources, command.samples);
  if (*edge) {
    table += "edge              " + FlowPath(**edge) + " (--edge " + ToString(**edge) +
             "): dP = " + PressureDropFormula(**edge) + ", fitted on |x| of the x " +
             (OpeningBranch(**edge) == OrificeBranch::kPositive ? "> 0" : "< 0") + " samples\n";
  }
  table += DeadzoneLine(deadzone);
  if (bootstrap) table += BootstrapTable(*fit, *bootstrap);

  if (!command.plot_dir.empty()) {
    if (auto written = WriteFitFigures(*fit, points, command.plot_dir); !written) {
      return cli::ReportError(kFitTool, written.error());
    }
  }
  const bool converged = fit->summary.IsSolutionUsable();
  cli::OutputOptions output = command.output;
  if (!converged) output.output_path.clear();  // never hand on a model that failed its check
  if (const int delivered = cli::Deliver(kFitTool, output, document, table + FlowSourceTable(*flows), out);
      delivered != 0) {
    return delivered;
  }
  if (!converged) {
    std::string message = ToString(fit->summary.termination) + ": " + fit->summary.message;
    if (!command.output.output_path.empty()) message += "; " + command.output.output_path + " not written";
    return cli::ReportError(kFitTool, CheckFailed(message).error());
  }
  return static_cast<int>(ExitCode::kOk);
}

cli::Runner SetupMapFitCommand(CLI::App& tool) {
  auto options = std::make_shared<MapFitCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("fit",
                          "Fit the modified orifice equation (thesis eq 3.8) to static-flow recordings: "
                          "Nelder-Mead then Ceres, uncertainty, baselines");
  command->add_option("RUN", options->runs, "Static-flow recordings (CSV, MAT or HDF5)")->required();
  command->add_flag("--samples", options->samples, "Fit every sample instead of the steady-window means");
  command->add_flag("--held-spool", options->held_spool,
                    "With --samples: only the samples while the spool is held (0.5 s or more within the "
                    "window x tolerance, any dP), leaving out its travel to each position");
  command->add_option("--branch", options->branch,
                      "Directional data: positive (x > 0), negative (x < 0 on |x|) or mirrored "
                      "(both on |x|); required when the data has x < 0");
  command->add_option("--edge", options->edge,
                      "Fit one metering edge: PA (dP = ps - p1, x > 0), AT (p1 - pt, x < 0), PB (ps - p2, "
                      "x < 0) or BT (p2 - pt, x > 0), from the port pressures; on |x|, the edge's flow "
                      "positive. Default: the dp column (meter-in)");
  command->add_option("--weighting", options->weighting,
                      "relative (r = Q_model/Q - 1, default) or absolute (thesis eq 3.9)");
  command->add_option("--loss", options->loss, "Robust loss for meter spikes: none, huber, cauchy");
  command->add_option("--start", options->start_path, "Also start from this model document");
  command->add_flag("--uniform-weights", options->uniform_weights,
                    "Weight window means equally instead of by 1/(standard error)");
  command
      ->add_option("--fix", options->fix,
                   "Hold a coefficient of eq 3.8 at a value, Ck=VALUE (repeatable), SI: C1, C2 in "
                   "m^2/(s Pa^1.5), C3, C6 in 1/m, C4, C5 in m^2/(s Pa^0.5)")
      ->allow_extra_args(false);
  command->add_option("--window-x-tol-mm", options->window_x_tol_mm, "Steady window: spool tolerance [mm]")
      ->capture_default_str();
  command
      ->add_option("--window-dp-tol-mpa", options->window_dp_tol_mpa,
                   "Steady window: absolute dP tolerance [MPa] (also 3 % of dP)")
      ->capture_default_str();
  command->add_option("--window-min-s", options->window_min_s, "Steady window: shortest hold averaged [s]")
      ->capture_default_str();
  command->add_option("--spool-tol-mm", options->spool_tol_mm, "Points closer in x are one spool position [mm]")
      ->capture_default_str();
  command->add_option("--plot", options->plot_dir, "Write fit_flow.png and fit_residuals.png into this folder");
  command->add_option("--bootstrap", options->bootstrap,
                      "Parametric bootstrap with N replicates: data simulated from the fitted model under its "
                      "noise model, refitted; percentile 95 % intervals and SEs beside the linear ones");
  command->add_option("--seed", options->seed,
                      "Seed of the bootstrap's noise (default " + std::to_string(kDefaultBootstrapSeed) +
                          "; recorded in the document)");
  cli::AddFlowSourceOptions(*command, options->flow_source);
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options]() { return RunMapFit(*options, std::cout); };
}

}  // namespace valvemap

#include "valvemap/zone_command.h"

#include <iostream>
#include <memory>

#include "base/provenance.h"
#include "orifice/flow_source.h"
#include "orifice/metering_edge.h"
#include "orifice/orifice_model_file.h"
#include "plot/heat_map.h"
#include "valvemap/commands.h"
#include "zone/zone_analysis.h"
#include "zone/zone_document.h"

namespace valvemap {
namespace {

constexpr const char* kZoneTool = "valvemap zone";

Expected<ZoneOptions> ToZoneOptions(const ZoneCommandOptions& command) {
  ZoneOptions options;
  options.threshold_percent = command.threshold_percent;
  options.min_count = command.min_count;
  options.max_delay_s = command.max_delay_s;
  Expected<ZoneAxes> axes = ZoneAxesFromString(command.axes);
  if (!axes) return std::unexpected(axes.error());
  options.axes = *axes;
  Expected<ZoneStatistic> statistic = ZoneStatisticFromString(command.statistic);
  if (!statistic) return std::unexpected(statistic.error());
  options.statistic = *statistic;
  if (Expected<void> grid = ParseGrid(command.grid, &options); !grid) {
    return std::unexpected(grid.error());
  }
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  return options;
}

nlohmann::json OptionsJson(const ZoneCommandOptions& command) {
  return {{"threshold_percent", command.threshold_percent},
          {"statistic", command.statistic},
          {"axes", command.axes},
          {"grid", command.grid},
          {"min_count", command.min_count},
          {"max_delay_s", command.max_delay_s},
          {"ingest", command.ingest.ToJson()},
          {"flow_source", command.flow_source.ToJson()}};
}

}  // namespace

int RunZone(const ZoneCommandOptions& command, std::ostream& out) {
  Expected<ZoneOptions> options = ToZoneOptions(command);
  if (!options) return cli::ReportError(kZoneTool, options.error());
  Expected<ReadOptions> read = command.flow_source.ToReadOptions(command.ingest, {});
  if (!read) return cli::ReportError(kZoneTool, read.error());
  Expected<OrificeModelFile> model = ReadOrificeModel(command.model_path);
  if (!model) return cli::ReportError(kZoneTool, model.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kZoneTool, command.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kZoneTool, recordings.error());
  // A map of one metering edge (valvemap fit --edge) is checked on that edge's pressure drop and
  // flow, as it was fitted (the flow from displacement with its work port's area).
  Expected<std::optional<MeteringEdge>> edge = ModelEdge(*model, command.model_path);
  if (!edge) return cli::ReportError(kZoneTool, edge.error());
  Expected<std::vector<DisplacementFlow>> flows = command.flow_source.Apply(kZoneTool, &*recordings, *edge, std::cerr);
  if (!flows) return cli::ReportError(kZoneTool, flows.error());
  if (*edge) {
    for (Recording& recording : *recordings) {
      if (Expected<EdgeFlowSign> selected = SelectMeteringEdge(**edge, &recording); !selected) {
        return cli::ReportError(kZoneTool, selected.error());
      }
    }
  }

  std::vector<ZoneRun> runs;
  for (std::size_t i = 0; i < recordings->size(); ++i) {
    const Recording& recording = (*recordings)[i];
    if (!flows->empty() && (*flows)[i].kept == 0) {
      // A run whose cylinder never moved steadily (a deadzone opening, say) has no flow to map.
      std::cerr << kZoneTool << ": warning: " << recording.source
                << ": no sample kept by the flow from displacement: not mapped\n";
      continue;
    }
    Expected<ZoneRun> run = MakeZoneRun(recording, model->model);
    if (!run) return cli::ReportError(kZoneTool, run.error());
    if (run->unusable > 0) {
      std::cerr << kZoneTool << ": warning: " << recording.source << ": " << run->unusable
                << " samples off the model's branch, with dP <= 0 Pa or Q = 0 m^3/s left out\n";
    }
    if (run->not_held > 0) {
      std::cerr << kZoneTool << ": warning: " << recording.source << ": " << run->not_held
                << " samples while the spool was not held left out of the map\n";
    }
    runs.push_back(std::move(*run));
  }
  Expected<ZoneAnalysis> analysis = AnalyseZone(runs, *options);
  if (!analysis) return cli::ReportError(kZoneTool, analysis.error());
  for (const std::string& source : analysis->skipped) {
    std::cerr << kZoneTool << ": warning: " << source
              << ": no sample with the spool held, the flow measured and dP > 0 Pa: not mapped\n";
  }
  for (const DynamicCheck& check : analysis->dynamic) {
    if (check.delay.at_search_limit) {
      std::cerr << kZoneTool << ": warning: " << check.source << ": delay at the search limit " << command.max_delay_s
                << " s; raise --max-delay\n";
    }
  }

  std::vector<std::string> inputs{command.model_path};
  inputs.insert(inputs.end(), command.runs.begin(), command.runs.end());
  Expected<nlohmann::json> provenance = MakeProvenance(kZoneTool, inputs, OptionsJson(command));
  if (!provenance) return cli::ReportError(kZoneTool, provenance.error());
  nlohmann::ordered_json document = ZoneDocument(*analysis);
  document["flow_source"] = FlowSourceJson(*flows);
  document["provenance"] = *provenance;

  if (!command.png_path.empty()) {
    if (Expected<void> written = plot::WriteHeatMapPng(ZoneHeatMap(*analysis), command.png_path); !written) {
      return cli::ReportError(kZoneTool, written.error());
    }
  }
  if (const int delivered =
          cli::Deliver(kZoneTool, command.output, document, ZoneTable(*analysis) + FlowSourceTable(*flows), out);
      delivered != 0) {
    return delivered;
  }
  if (analysis->map.empty()) {
    return cli::ReportError(kZoneTool, CheckFailed(EmptyZoneMessage(*analysis)).error());
  }
  return static_cast<int>(ExitCode::kOk);
}

cli::Runner SetupZoneCommand(CLI::App& tool) {
  auto options = std::make_shared<ZoneCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("zone",
                          "Zone of confidence of a valve map: %RSRE map, zone polygon and rectangle, per-run "
                          "and dynamic checks (thesis Sec. 3.3)");
  command->add_option("MODEL", options->model_path, "Valve-map document (valvemap fit -o)")->required();
  command->add_option("RUN", options->runs, "Rig recordings (CSV, MAT or HDF5): static and time-varying tests")
      ->required();
  command->add_option("--threshold", options->threshold_percent,
                      "Largest %RSRE (eq 3.15) inside the zone [%] (thesis: 10)");
  command->add_option("--statistic", options->statistic, "Per-cell statistic compared with the threshold: mean or p95");
  command->add_option("--axes", options->axes, "The zone's plane: dp,q or x,dp");
  command->add_option("--grid", options->grid, "Cells NxM (across x up), e.g. 20x20");
  command->add_option("--min-count", options->min_count,
                      "Samples a cell needs; fewer is \"no data\", never in the zone");
  command->add_option("--max-delay", options->max_delay_s, "Largest line delay searched in the dynamic check [s]");
  command->add_option("--png", options->png_path, "Write the heat map (PNG) here");
  cli::AddFlowSourceOptions(*command, options->flow_source);
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunZone(*options, std::cout); };
}

}  // namespace valvemap

#include "valvemap/predict_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "base/atomic_file.h"
#include "log/csv_writer.h"
#include "orifice/flow_source.h"
#include "orifice/orifice_model_file.h"
#include "orifice/recording_prediction.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kPredictTool = "valvemap predict";

}  // namespace

int RunPredict(const PredictCommandOptions& command, std::ostream& out) {
  Expected<OrificeModelFile> model = ReadOrificeModel(command.model_path);
  if (!model) return cli::ReportError(kPredictTool, model.error());
  Expected<ReadOptions> read = command.flow_source.ToReadOptions(command.ingest, {Role::kSpool});
  if (!read) return cli::ReportError(kPredictTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kPredictTool, {command.run_path}, *read, std::cerr);
  if (!recordings) return cli::ReportError(kPredictTool, recordings.error());
  // A map of one metering edge (valvemap fit --edge) is predicted on that edge's pressure drop
  // and compared with its flow, as it was fitted (the flow from displacement with its work
  // port's area).
  Expected<std::optional<MeteringEdge>> edge = ModelEdge(*model, command.model_path);
  if (!edge) return cli::ReportError(kPredictTool, edge.error());
  Expected<std::vector<DisplacementFlow>> flows =
      command.flow_source.Apply(kPredictTool, &*recordings, *edge, std::cerr);
  if (!flows) return cli::ReportError(kPredictTool, flows.error());
  if (*edge) {
    if (Expected<EdgeFlowSign> selected = SelectMeteringEdge(**edge, &recordings->front()); !selected) {
      return cli::ReportError(kPredictTool, selected.error());
    }
  }
  const Recording& recording = recordings->front();
  Expected<RecordingPrediction> prediction = PredictRecording(model->model, recording);
  if (!prediction) return cli::ReportError(kPredictTool, prediction.error());
  if (prediction->off_branch > 0) {
    std::cerr << kPredictTool << ": warning: " << recording.source << ": " << prediction->off_branch
              << " rows off the model's " << ToString(model->model.branch)
              << " branch or with dP <= 0 Pa: q_model = 0\n";
  }
  if (prediction->outside_domain > 0) {
    std::cerr << kPredictTool << ": warning: " << recording.source << ": " << prediction->outside_domain
              << " rows outside the model's fitted domain (extrapolated)\n";
  }

  std::vector<OutputColumn> columns;
  for (const Column& column : recording.columns) {
    columns.push_back({column.name, column.unit_text, column.values});
  }
  columns.push_back({"q_model", "L/min", prediction->q_model_m3_per_s});
  if (!prediction->rsre_pct.empty()) columns.push_back({"rsre_pct", "", prediction->rsre_pct});
  std::vector<std::pair<std::string, std::string>> metadata = {
      {"predicted_by", "valvemap predict " + command.model_path}, {"source", recording.source}};
  if (!flows->empty()) metadata.push_back({"flow_source", FlowSourceJson(*flows).dump()});
  if (command.output_path.empty()) {
    out << FormatRecording(metadata, columns);
    return static_cast<int>(ExitCode::kOk);
  }
  if (auto written = WriteRecording(command.output_path, metadata, columns); !written) {
    return cli::ReportError(kPredictTool, written.error());
  }
  char line[256];
  std::snprintf(line, sizeof line, "%s: %zu rows -> %s; mean %%RSRE %.3f %%, max %.3f %%\n", recording.source.c_str(),
                recording.rows, command.output_path.c_str(), prediction->mean_rsre_pct, prediction->max_rsre_pct);
  out << line << FlowSourceTable(*flows);
  return static_cast<int>(ExitCode::kOk);
}

cli::Runner SetupPredictCommand(CLI::App& tool) {
  auto options = std::make_shared<PredictCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("predict", "Valve-map flow (eq 3.8) and %RSRE (eq 3.15) for every row of a recording");
  command->add_option("MODEL", options->model_path, "Valve-map document (valvemap fit -o)")->required();
  command
      ->add_option("RUN", options->run_path,
                   "Recording (CSV, MAT or HDF5) with x and dp (or p1, p2; for a map of one edge, fit --edge, that "
                   "edge's port pressures)")
      ->required();
  command->add_option("-o,--output", options->output_path, "Write the CSV here (atomically)");
  cli::AddFlowSourceOptions(*command, options->flow_source);
  cli::AddIngestOptions(*command, options->ingest);
  return [options]() { return RunPredict(*options, std::cout); };
}

}  // namespace valvemap

// valvesim score-step: the spool-step figures (rise time, overshoot, steady-state error,
// settling) of recorded spool-loop runs, read by the same function as `valvesim mrc-step`'s.
#include <iostream>
#include <memory>

#include "base/json_document.h"
#include "base/provenance.h"
#include "proof/recorded_run_scores.h"
#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupScoreStepCommand(CLI::App& tool) {
  auto options = std::make_shared<ScoreStepCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("score-step",
                          "Spool-step figures of recorded runs (t, x_cmd, x; the `valvesim mrc-step --csv` records as "
                          "they are): rise time, overshoot, steady-state error, settling");
  command->add_option("RUN", options->runs, "Recorded runs (CSV)")->required();
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunScoreStep(*options, std::cout); };
}

int RunScoreStep(const ScoreStepCommandOptions& options, std::ostream& out) {
  constexpr const char* kTool = "valvesim score-step";
  Expected<ReadOptions> read = options.ingest.ToReadOptions({Role::kTime, Role::kSpoolCommand, Role::kSpool});
  if (!read) return cli::ReportError(kTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kTool, options.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kTool, recordings.error());
  std::vector<proof::RecordedStepScore> runs;
  for (const Recording& recording : *recordings) {
    Expected<proof::RecordedStepScore> score = proof::ScoreRecordedStep(recording);
    if (!score) return cli::ReportError(kTool, score.error());
    runs.push_back(*score);
  }
  Expected<nlohmann::json> provenance = MakeProvenance(kTool, options.runs, options.ingest.ToJson());
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName("score-step", 1);
  document["provenance"] = *provenance;
  document.update(proof::RecordedStepJson(runs));
  return cli::Deliver(kTool, options.output, document, proof::RecordedStepTable(runs), out);
}

}  // namespace valvemap

// valvesim score-lffc: the LFFC figures (mean/max %RSRE, in-zone fraction, drift, tip error) of
// recorded closed-loop runs, read by the same function as `valvesim lffc`'s (lib/proof).
#include <iostream>
#include <memory>

#include "base/json_document.h"
#include "base/provenance.h"
#include "proof/recorded_run_scores.h"
#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupScoreLffcCommand(CLI::App& tool) {
  auto options = std::make_shared<ScoreLffcCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "score-lffc",
      "LFFC figures of recorded closed-loop runs (t, theta, theta_d, optional in_zone; the "
      "`valvesim lffc --csv` records as they are): mean/max %RSRE, in-zone fraction, drift, tip error");
  command->add_option("RUN", options->runs, "Recorded runs (CSV)")->required();
  command->add_option("--rig", options->rig_path,
                      "Rig description whose range of motion (end stops) the rules use (default: the thesis rig)");
  command
      ->add_option("--tip-length-m", options->loop.tip_link_length_m,
                   "Pivot-to-tip length for the tip's vertical error [m]")
      ->capture_default_str();
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunScoreLffc(*options, std::cout); };
}

int RunScoreLffc(const ScoreLffcCommandOptions& options, std::ostream& out) {
  constexpr const char* kTool = "valvesim score-lffc";
  if (Expected<void> valid = options.loop.Validate(); !valid) return cli::ReportError(kTool, valid.error());
  const Expected<sim::Rig> rig = sim::ReadRig(options.rig_path);
  if (!rig) return cli::ReportError(kTool, rig.error());
  Expected<ReadOptions> read = options.ingest.ToReadOptions({Role::kTime, Role::kAngle, Role::kDesiredAngle});
  if (!read) return cli::ReportError(kTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kTool, options.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kTool, recordings.error());
  const proof::LffcScoringRules rules = proof::ScoringRules(options.loop, rig->arm.geometry);
  std::vector<proof::RecordedLffcScore> runs;
  for (const Recording& recording : *recordings) {
    Expected<proof::RecordedLffcScore> score = proof::ScoreRecordedLffcRun(recording, rules);
    if (!score) return cli::ReportError(kTool, score.error());
    if (!score->zone_recorded) {
      std::cerr << kTool << ": warning: " << recording.source << ": no in_zone column: in-zone fraction not reported\n";
    }
    runs.push_back(*score);
  }
  nlohmann::json ingest = options.ingest.ToJson();
  ingest["rig"] = options.rig_path.empty() ? "default" : options.rig_path;
  ingest["tip_length_m"] = options.loop.tip_link_length_m;
  Expected<nlohmann::json> provenance = MakeProvenance(kTool, options.runs, ingest);
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName("score-lffc", 1);
  document["provenance"] = *provenance;
  document.update(proof::RecordedLffcJson(runs, rules));
  return cli::Deliver(kTool, options.output, document, proof::RecordedLffcTable(runs, rules), out);
}

}  // namespace valvemap

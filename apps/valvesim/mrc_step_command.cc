// valvesim mrc-step: the exported model-reference spool controller in the loop on the simulated
// valve, ports blocked (thesis Sec. 2.3, Figs. 2.31-2.33). lib/proof does the work.
#include <iostream>
#include <memory>

#include "base/json_document.h"
#include "base/provenance.h"
#include "proof/loop_parameters.h"
#include "proof/mrc_step.h"
#include "proof/proof_report.h"
#include "valvesim/bundled_pipeline.h"
#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupMrcStepCommand(CLI::App& tool) {
  auto options = std::make_shared<MrcStepCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("mrc-step",
                          "Runtime MRC spool controller on the simulated valve, ports blocked: 1/1.5/2 mm steps at "
                          "3.45/5.17/6.89 MPa (Sec. 2.3); rise time, overshoot, steady-state error, settling");
  valvesim::AddLoopOptions(*command, options->documents, options->rig_path, options->procedure.seed,
                           options->procedure.temperature_degC, options->bundled);
  valvesim::AddScaledList(*command, "--steps-mm", options->steps_mm, 1e-3, "Spool steps [mm] (default 1,1.5,2)");
  valvesim::AddScaledList(*command, "--supply-MPa", options->supply_MPa, 1e6,
                          "Supply pressures [MPa] (default 3.45,5.17,6.89)");
  command->add_option("--duration-s", options->procedure.duration_s, "Record length per step [s]")
      ->capture_default_str();
  command->add_option("--plot", options->plot_directory, "Write one PNG per case into this folder");
  command->add_option(
      "--csv", options->csv_directory,
      "Write each case's record (control-period rows, rig-log CSV: t, x_cmd, x_ref, x, lvdt_reading, v) "
      "into this folder");
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunMrcStep(*options, std::cout); };
}

int RunMrcStep(const MrcStepCommandOptions& options, std::ostream& out) {
  constexpr const char* kTool = "valvesim mrc-step";
  proof::MrcStepOptions procedure = options.procedure;
  options.steps_mm.ApplyTo(procedure.steps_m);
  options.supply_MPa.ApplyTo(procedure.supplies_Pa);
  if (Expected<void> valid = procedure.Validate(); !valid) return cli::ReportError(kTool, valid.error());
  const Expected<sim::Rig> rig = sim::ReadRig(options.rig_path);
  if (!rig) return cli::ReportError(kTool, rig.error());
  Expected<proof::LoopInputs> inputs = valvesim::LoadLoop(options.documents, options.bundled, std::cerr);
  if (!inputs) return cli::ReportError(kTool, inputs.error());
  const Expected<proof::MrcStepSummary> summary =
      proof::RunMrcSteps(*rig, *inputs->parameters.spool_controller, procedure);
  if (!summary) return cli::ReportError(kTool, summary.error());
  if (!options.plot_directory.empty()) {
    if (Expected<std::vector<std::string>> plots = proof::WriteMrcStepPlots(*summary, options.plot_directory); !plots) {
      return cli::ReportError(kTool, plots.error());
    }
  }
  if (!options.csv_directory.empty()) {
    if (Expected<std::vector<std::string>> files = proof::WriteMrcStepRecordings(*summary, options.csv_directory);
        !files) {
      return cli::ReportError(kTool, files.error());
    }
  }
  Expected<nlohmann::json> provenance =
      MakeProvenance(kTool, inputs->input_files,
                     {{"seed", procedure.seed},
                      {"temperature_degC", procedure.temperature_degC},
                      {"rig", options.rig_path.empty() ? "default" : options.rig_path}});
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName("mrc-step", 1);
  document["provenance"] = *provenance;
  document.update(proof::MrcStepJson(*summary, procedure));
  return cli::Deliver(kTool, options.output, document, inputs->banner + proof::MrcStepTable(*summary, procedure), out);
}

}  // namespace valvemap

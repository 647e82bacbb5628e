// valvesim lffc: the exported linearizing feedforward controller (thesis Fig. 5.8) in the loop on
// the simulated valve, hoses, cylinder and arm; the test matrix of Sec. 5.5. lib/proof does the work.
#include <algorithm>
#include <iostream>
#include <memory>

#include "base/json_document.h"
#include "base/provenance.h"
#include "export/map_adaptation.h"
#include "proof/lffc_drift.h"
#include "proof/lffc_run.h"
#include "proof/loop_parameters.h"
#include "proof/proof_report.h"
#include "valvesim/bundled_pipeline.h"
#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupLffcCommand(CLI::App& tool) {
  auto options = std::make_shared<LffcCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "lffc",
      "Runtime LFFC on the simulated valve + hoses + cylinder + arm: the thesis's Sec. 5.5 matrix "
      "(24 constant velocities, 3 sinusoids (+3 with eq 5.11), varying supply), mean %RSRE beside the thesis");
  valvesim::AddLoopOptions(*command, options->documents, options->rig_path, options->loop.seed,
                           options->loop.temperature_degC, options->bundled);
  command
      ->add_option("--tip-length-m", options->loop.tip_link_length_m,
                   "Pivot-to-tip length for the tip's vertical error [m]")
      ->capture_default_str();
  command->add_flag("--no-preview{false}", options->loop.preview,
                    "Give the controller the desired velocity now, not the reference model's lag ahead (the "
                    "thesis's controller; default: preview, and each case also without it)");
  command->add_flag("--no-reversal-lead{false}", options->loop.reversal_lead,
                    "With preview, do not send the spool across the overlap ahead of a reversal (the "
                    "controller's reversal_lead_s; default: it does)");
  command->add_option("--case", options->case_names, "Run only these cases (names as in the table). Repeatable");
  command->add_option("--plot", options->plot_directory,
                      "Write one PNG per case (desired vs measured angular velocity) into this folder");
  command->add_option("--csv", options->csv_directory,
                      "Write each case's closed-loop record (1 ms rows, rig-log CSV) into this folder");
  command->add_flag("--drift", options->drift,
                    "Run the constant-velocity cases back to back on a valve whose flow gain drifts (--drift-change "
                    "over --drift-ramp-s), each with the exported maps and with the online map update "
                    "(vm_map_update, thesis future work 3)");
  command
      ->add_option("--drift-change", options->drift_options.drift.change,
                   "With --drift: the flow gain's relative change at the end of the ramp (-0.1: -10 %)")
      ->capture_default_str();
  command
      ->add_option("--drift-ramp-s", options->drift_options.drift.ramp_s,
                   "With --drift: how long the ramp takes from the session's start [s]")
      ->capture_default_str();
  command
      ->add_option("--adapt-bound", options->adapt_bound,
                   "With --drift: the update's bound on each coefficient's excursion (20% or 0.2)")
      ->capture_default_str();
  command
      ->add_option("--forgetting", options->drift_options.adaptation.forgetting,
                   "With --drift: the update's forgetting factor (valvemap export --adapt)")
      ->capture_default_str();
  command
      ->add_option("--covariance-initial", options->drift_options.adaptation.covariance_initial,
                   "With --drift: the update's initial covariance (valvemap export --adapt)")
      ->capture_default_str();
  command
      ->add_option("--covariance-max", options->drift_options.adaptation.covariance_max,
                   "With --drift: the update's bound on the covariance's trace")
      ->capture_default_str();
  command
      ->add_option("--common-drift", options->drift_options.adaptation.common_drift,
                   "With --drift: the update's random walk of the common flow gain per update")
      ->capture_default_str();
  command
      ->add_option("--steady-window-s", options->drift_options.adaptation.steady_window_s,
                   "With --drift: the steadiness gate's window [s]")
      ->capture_default_str();
  command
      ->add_option("--steady-tolerance", options->drift_options.adaptation.steady_tolerance,
                   "With --drift: the steadiness gate's tolerance (fraction of the running means)")
      ->capture_default_str();
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunLffc(*options, std::cout); };
}

namespace {

// --drift: the constant-velocity cases of `cases` as one session on a drifting valve.
int RunLffcDrift(const LffcCommandOptions& options, const sim::Rig& rig, const vm_feedforward_controller& controller,
                 const std::vector<proof::LffcCase>& cases, const proof::LoopInputs& inputs, std::ostream& out) {
  constexpr const char* kTool = "valvesim lffc";
  proof::LffcDriftOptions drift = options.drift_options;
  Expected<double> bound = ParseFraction(options.adapt_bound, "--adapt-bound");
  if (!bound) return cli::ReportError(kTool, bound.error());
  drift.adaptation.bound = *bound;
  const Expected<std::vector<proof::LffcDriftCase>> results =
      proof::RunLffcDriftMatrix(rig, controller, cases, options.loop, drift);
  if (!results) return cli::ReportError(kTool, results.error());
  Expected<nlohmann::json> provenance =
      MakeProvenance(kTool, inputs.input_files,
                     {{"seed", options.loop.seed},
                      {"temperature_degC", options.loop.temperature_degC},
                      {"preview", options.loop.preview},
                      {"reversal_lead", options.loop.reversal_lead},
                      {"meter_out_bias_m", options.documents.meter_out_bias_m},
                      {"rig", options.rig_path.empty() ? "default" : options.rig_path},
                      {"cases", options.case_names},
                      {"drift_change", drift.drift.change},
                      {"drift_ramp_s", drift.drift.ramp_s},
                      {"adapt_bound", drift.adaptation.bound},
                      {"forgetting", drift.adaptation.forgetting},
                      {"covariance_initial", drift.adaptation.covariance_initial},
                      {"covariance_max", drift.adaptation.covariance_max},
                      {"common_drift", drift.adaptation.common_drift},
                      {"steady_window_s", drift.adaptation.steady_window_s},
                      {"steady_tolerance", drift.adaptation.steady_tolerance}});
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName("lffc-drift", 1);
  document["provenance"] = *provenance;
  document.update(proof::LffcDriftJson(*results, drift));
  return cli::Deliver(kTool, options.output, document,
                      inputs.banner + proof::LffcDriftTable(*results, options.loop, drift), out);
}

}  // namespace

int RunLffc(const LffcCommandOptions& options, std::ostream& out) {
  constexpr const char* kTool = "valvesim lffc";
  if (Expected<void> valid = options.loop.Validate(); !valid) return cli::ReportError(kTool, valid.error());
  std::vector<proof::LffcCase> cases;
  for (const proof::LffcCase& c : proof::ThesisLffcMatrix()) {
    if (options.case_names.empty() ||
        std::find(options.case_names.begin(), options.case_names.end(), c.name) != options.case_names.end()) {
      cases.push_back(c);
    }
  }
  if (cases.size() < std::max<std::size_t>(1, options.case_names.size())) {
    std::string known;
    for (const proof::LffcCase& c : proof::ThesisLffcMatrix()) known += " " + c.name;
    return cli::ReportError(kTool, {Error::Kind::kUsage, "--case: unknown case name; the cases are:" + known});
  }
  const Expected<sim::Rig> rig = sim::ReadRig(options.rig_path);
  if (!rig) return cli::ReportError(kTool, rig.error());
  Expected<proof::LoopInputs> inputs = valvesim::LoadLoop(options.documents, options.bundled, std::cerr);
  if (!inputs) return cli::ReportError(kTool, inputs.error());
  const vm_feedforward_controller controller = proof::MakeFeedforwardController(inputs->parameters, *rig);
  if (options.drift) return RunLffcDrift(options, *rig, controller, cases, *inputs, out);
  const Expected<std::vector<proof::LffcResult>> results = proof::RunLffcMatrix(*rig, controller, cases, options.loop);
  if (!results) return cli::ReportError(kTool, results.error());
  if (!options.plot_directory.empty()) {
    if (Expected<std::vector<std::string>> plots = proof::WriteLffcPlots(*results, options.plot_directory); !plots) {
      return cli::ReportError(kTool, plots.error());
    }
  }
  if (!options.csv_directory.empty()) {
    if (Expected<std::vector<std::string>> files = proof::WriteLffcRecordings(*results, options.csv_directory);
        !files) {
      return cli::ReportError(kTool, files.error());
    }
  }
  Expected<nlohmann::json> provenance =
      MakeProvenance(kTool, inputs->input_files,
                     {{"seed", options.loop.seed},
                      {"temperature_degC", options.loop.temperature_degC},
                      {"preview", options.loop.preview},
                      {"reversal_lead", options.loop.reversal_lead},
                      {"meter_out_bias_m", options.documents.meter_out_bias_m},
                      {"rig", options.rig_path.empty() ? "default" : options.rig_path},
                      {"cases", options.case_names}});
  if (!provenance) return cli::ReportError(kTool, provenance.error());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName("lffc", 1);
  document["provenance"] = *provenance;
  document.update(proof::LffcJson(*results, options.loop));
  return cli::Deliver(kTool, options.output, document, inputs->banner + proof::LffcTable(*results, options.loop), out);
}

}  // namespace valvemap

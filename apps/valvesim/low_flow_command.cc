#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupLowFlowCommand(CLI::App& tool) {
  auto options = std::make_shared<LowFlowCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "low-flow",
      "Low-flow test (Sec. 3.2.3): arm cylinder as load, x 0.2-2.6 mm by 0.2, Ps 3.44-6.89 MPa by 0.69; "
      "the arm raised (spool +x, P->A: low-flow_*.csv) and lowered (spool -x, A->T: low-flow-out_*.csv)");
  valvesim::AddCommonOptions(*command, options->common);
  valvesim::AddScaledList(*command, "--spool-mm", options->spool_mm, 1e-3, "Spool positions [mm]");
  valvesim::AddScaledList(*command, "--supply-MPa", options->supply_MPa, 1e6, "Supply pressures [MPa]");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command
      ->add_option("--max-duration-s", options->procedure.max_duration_s,
                   "Longest run [s] (a run ends at the top of the arm's range)")
      ->capture_default_str();
  command
      ->add_option("--direction", options->direction,
                   "both, extension (the arm raised, meter-in P->A) or retraction (lowered under its "
                   "own weight, meter-out A->T)")
      ->check(CLI::IsMember({"both", "extension", "retraction"}))
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunLowFlow(*options, std::cout); };
}

int RunLowFlow(const LowFlowCommandOptions& options, std::ostream& out) {
  sim::LowFlowOptions procedure = options.procedure;
  options.spool_mm.ApplyTo(procedure.spool_m);
  options.supply_MPa.ApplyTo(procedure.supply_Pa);
  procedure.extension = options.direction != "retraction";
  procedure.retraction = options.direction != "extension";
  return valvesim::RunProcedure(
      "low-flow", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateLowFlow(setup, procedure); }, out);
}

}  // namespace valvemap

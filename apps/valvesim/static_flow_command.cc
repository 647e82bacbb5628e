#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupStaticFlowCommand(CLI::App& tool) {
  auto options = std::make_shared<StaticFlowCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "static-flow",
      "Static flow test (Sec. 3.2.1): spool held, load pressure raised in steps, one CSV per spool position");
  valvesim::AddCommonOptions(*command, options->common);
  valvesim::AddScaledList(*command, "--spool-mm", options->spool_mm, 1e-3,
                          "Spool positions [mm] (default 0.6,1.0,...,3.0)");
  valvesim::AddScaledList(*command, "--load-MPa", options->load_MPa, 1e6,
                          "Load pressure steps [MPa] (default 0.5,1.5,...,5.5)");
  command->add_option("--supply-MPa", options->supply_MPa, "Supply pressure [MPa] (default 6.89)");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--step-s", options->procedure.step_duration_s, "Duration of each load step [s] (>= 10)")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunStaticFlow(*options, std::cout); };
}

int RunStaticFlow(const StaticFlowCommandOptions& options, std::ostream& out) {
  sim::StaticFlowOptions procedure = options.procedure;
  options.spool_mm.ApplyTo(procedure.spool_m);
  options.load_MPa.ApplyTo(procedure.load_Pa);
  if (options.supply_MPa != 0.0) procedure.supply_Pa = options.supply_MPa * 1e6;
  return valvesim::RunProcedure(
      "static-flow", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateStaticFlow(setup, procedure); }, out);
}

}  // namespace valvemap

#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupPrimaryStepCommand(CLI::App& tool) {
  auto options = std::make_shared<PrimaryStepCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "primary-step", "Primary-stage steps (Sec. 2.2.2.1): 0.5, 1.5, 3 V at 4.48 MPa, 0.1 s records at 10 kHz");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--volts", options->procedure.command_V, "Step voltages [V]")->delimiter(',');
  command->add_option("--supply-MPa", options->supply_MPa, "Supply pressure [MPa] (default 4.48)");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample (and command) rate [Hz]")
      ->capture_default_str();
  return [options] { return RunPrimaryStep(*options, std::cout); };
}

int RunPrimaryStep(const PrimaryStepCommandOptions& options, std::ostream& out) {
  sim::PrimaryStepOptions procedure = options.procedure;
  if (options.supply_MPa != 0.0) procedure.supply_Pa = options.supply_MPa * 1e6;
  return valvesim::RunProcedure(
      "primary-step", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulatePrimaryStep(setup, procedure); }, out);
}

}  // namespace valvemap

#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupMainStepCommand(CLI::App& tool) {
  auto options = std::make_shared<MainStepCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "main-step", "Main-stage step (Sec. 2.2.3.2): 0.5 V at 4.48 MPa, 28.6/29.4/30.2 degC, 50 s records");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--volts", options->procedure.command_V, "Step voltage [V]")->capture_default_str();
  command->add_option("--supply-MPa", options->supply_MPa, "Supply pressure [MPa] (default 4.48)");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperatures [degC]")
      ->delimiter(',');
  command->add_option("--duration-s", options->procedure.duration_s, "Record length [s]")->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunMainStep(*options, std::cout); };
}

int RunMainStep(const MainStepCommandOptions& options, std::ostream& out) {
  sim::MainStepOptions procedure = options.procedure;
  if (options.supply_MPa != 0.0) procedure.supply_Pa = options.supply_MPa * 1e6;
  return valvesim::RunProcedure(
      "main-step", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateMainStep(setup, procedure); }, out);
}

}  // namespace valvemap

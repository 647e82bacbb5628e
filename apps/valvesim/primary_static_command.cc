#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupPrimaryStaticCommand(CLI::App& tool) {
  auto options = std::make_shared<PrimaryStaticCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "primary-static", "Primary-stage staircase (Sec. 2.2.1.5): 0 -> 2.5 V by 0.5 V, 5 s each, at several Ps");
  valvesim::AddCommonOptions(*command, options->common);
  valvesim::AddScaledList(*command, "--supply-MPa", options->supply_MPa, 1e6,
                          "Supply pressures [MPa] (default 3.45,5.17,6.89)");
  command->add_option("--repeats", options->procedure.repeats, "Runs per supply pressure")->capture_default_str();
  command->add_option("--step-s", options->procedure.step_duration_s, "Duration of each voltage step [s]")
      ->capture_default_str();
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunPrimaryStatic(*options, std::cout); };
}

int RunPrimaryStatic(const PrimaryStaticCommandOptions& options, std::ostream& out) {
  sim::PrimaryStaticOptions procedure = options.procedure;
  options.supply_MPa.ApplyTo(procedure.supply_Pa);
  return valvesim::RunProcedure(
      "primary-static", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulatePrimaryStatic(setup, procedure); }, out);
}

}  // namespace valvemap

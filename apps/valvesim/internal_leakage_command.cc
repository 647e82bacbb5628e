#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupInternalLeakageCommand(CLI::App& tool) {
  auto options = std::make_shared<InternalLeakageCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("internal-leakage",
                          "Internal leakage (ISO 10770-1): ports blocked, the tank return on a low-range meter "
                          "over a slow command staircase triangle");
  valvesim::AddValveTestOptions(*command, *options);
  command->add_option("--meter-full-scale-lpm", options->meter_full_scale_lpm, "Leakage meter full scale [L/min]")
      ->capture_default_str();
  return [options] { return RunInternalLeakage(*options, std::cout); };
}

int RunInternalLeakage(InternalLeakageCommandOptions options, std::ostream& out) {
  options.ApplyValveDrop();
  const sim::InternalLeakageOptions procedure{options.triangle, options.conditions,
                                              options.meter_full_scale_lpm / 60000.0};
  return valvesim::RunProcedure(
      "internal-leakage", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateInternalLeakage(setup, procedure); }, out);
}

}  // namespace valvemap

#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupPressureGainCommand(CLI::App& tool) {
  auto options = std::make_shared<PressureGainCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "pressure-gain", "Pressure gain (ISO 10770-1): ports blocked, a fine command staircase triangle through null");
  valvesim::AddValveTestOptions(*command, *options);
  return [options] { return RunPressureGain(*options, std::cout); };
}

int RunPressureGain(PressureGainCommandOptions options, std::ostream& out) {
  options.ApplyValveDrop();
  const sim::PressureGainOptions procedure{options.triangle, options.conditions};
  return valvesim::RunProcedure(
      "pressure-gain", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulatePressureGain(setup, procedure); }, out);
}

}  // namespace valvemap

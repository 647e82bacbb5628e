#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupFlowTriangleCommand(CLI::App& tool) {
  auto options = std::make_shared<FlowTriangleCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("flow-triangle",
                          "Flow versus command (ISO 10770-1): ports A and B joined through the meter, the valve drop "
                          "held, a slow command staircase triangle through both polarities");
  valvesim::AddValveTestOptions(*command, *options);
  return [options] { return RunFlowTriangle(*options, std::cout); };
}

int RunFlowTriangle(FlowTriangleCommandOptions options, std::ostream& out) {
  options.ApplyValveDrop();
  const sim::FlowTriangleOptions procedure{options.triangle, options.conditions};
  return valvesim::RunProcedure(
      "flow-triangle", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateFlowTriangle(setup, procedure); }, out);
}

}  // namespace valvemap

#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupPrimaryRampCommand(CLI::App& tool) {
  auto options = std::make_shared<PrimaryRampCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "primary-ramp", "Primary-stage ramps (Sec. 2.2.1.5): 0 -> +-5 V -> 0 at 5.17 MPa (hysteresis, saturation)");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--peak-V", options->procedure.peak_V, "Ramp peak [V]")->capture_default_str();
  command->add_option("--ramp-V-per-s", options->procedure.ramp_rate_V_per_s, "Ramp rate [V/s]")->capture_default_str();
  command->add_option("--supply-MPa", options->supply_MPa, "Supply pressure [MPa] (default 5.17)");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunPrimaryRamp(*options, std::cout); };
}

int RunPrimaryRamp(const PrimaryRampCommandOptions& options, std::ostream& out) {
  sim::PrimaryRampOptions procedure = options.procedure;
  if (options.supply_MPa != 0.0) procedure.supply_Pa = options.supply_MPa * 1e6;
  return valvesim::RunProcedure(
      "primary-ramp", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulatePrimaryRamp(setup, procedure); }, out);
}

}  // namespace valvemap

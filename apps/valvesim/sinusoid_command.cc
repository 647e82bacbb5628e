#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupSinusoidCommand(CLI::App& tool) {
  auto options = std::make_shared<SinusoidCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "sinusoid",
      "Flow-estimator test (Sec. 3.3.2): cylinder tracks 18 cm p-p sinusoids at 0.1/0.16/0.2 Hz, 4.13/5.52/6.89 MPa");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--frequency-Hz", options->procedure.frequency_Hz, "Frequencies [Hz]")->delimiter(',');
  valvesim::AddScaledList(*command, "--supply-MPa", options->supply_MPa, 1e6, "Supply pressures [MPa]");
  command->add_option("--amplitude-mm", options->amplitude_mm, "Cylinder amplitude [mm] (default 90)");
  command->add_option("--duration-s", options->procedure.duration_s, "Record length [s]")->capture_default_str();
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunSinusoid(*options, std::cout); };
}

int RunSinusoid(const SinusoidCommandOptions& options, std::ostream& out) {
  sim::SinusoidOptions procedure = options.procedure;
  options.supply_MPa.ApplyTo(procedure.supply_Pa);
  if (options.amplitude_mm != 0.0) procedure.amplitude_m = options.amplitude_mm * 1e-3;
  return valvesim::RunProcedure(
      "sinusoid", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateSinusoid(setup, procedure); }, out);
}

}  // namespace valvemap

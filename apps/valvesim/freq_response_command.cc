#include <iostream>
#include <memory>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupFreqResponseCommand(CLI::App& tool) {
  auto options = std::make_shared<FreqResponseCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "freq-response",
      "Spool-loop frequency response (ISO 10770-1): chirp and multisine of x_cmd at 25 and 90 % of the "
      "rated 1 mm, ports blocked and with flow, 60 s at 1 kHz");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--rated-mm", options->rated_mm,
                      "Rated spool command, the 100 % of the amplitudes [mm] (default 1)");
  command->add_option("--amplitudes-pct", options->procedure.amplitude_pct, "Amplitudes [% of rated]")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--signals", options->procedure.signals, "chirp, multisine")
      ->delimiter(',')
      ->capture_default_str();
  command
      ->add_option("--circuits", options->procedure.circuits, "blocked (ports blocked), flow (through the load valve)")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--f-low-Hz", options->procedure.f_low_Hz, "Lowest excited frequency [Hz]")
      ->capture_default_str();
  command->add_option("--f-high-Hz", options->procedure.f_high_Hz, "Highest excited frequency [Hz]")
      ->capture_default_str();
  command->add_option("--lines", options->procedure.multisine_lines, "Multisine lines")->capture_default_str();
  command->add_option("--duration-s", options->procedure.duration_s, "Record length [s]")->capture_default_str();
  command->add_option("--supply-MPa", options->supply_MPa, "Supply pressure [MPa] (default 6.89)");
  command->add_option("--load-MPa", options->load_MPa, "Load valve setting with flow [MPa] (default 3.45)");
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  return [options] { return RunFreqResponse(*options, std::cout); };
}

int RunFreqResponse(const FreqResponseCommandOptions& options, std::ostream& out) {
  sim::FreqResponseOptions procedure = options.procedure;
  constexpr double kMm = 1e-3, kMPa = 1e6;
  if (options.rated_mm != 0.0) procedure.rated_spool_m = options.rated_mm * kMm;
  if (options.supply_MPa != 0.0) procedure.supply_Pa = options.supply_MPa * kMPa;
  if (options.load_MPa != 0.0) procedure.load_Pa = options.load_MPa * kMPa;
  return valvesim::RunProcedure(
      "freq-response", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateFreqResponse(setup, procedure); }, out);
}

}  // namespace valvemap

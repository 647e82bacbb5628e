#include <iostream>
#include <memory>
#include <numbers>

#include "valvesim/commands.h"

namespace valvemap {

cli::Runner SetupKinematicsCommand(CLI::App& tool) {
  auto options = std::make_shared<KinematicsCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "kinematics",
      "Kinematics verification (Secs. 4.1-4.2, Figs. 4.5-4.6): RVDT angle and cylinder LVDT while an "
      "operator's random valve command moves the arm over its range");
  valvesim::AddCommonOptions(*command, options->common);
  valvesim::AddScaledList(*command, "--supply-MPa", options->supply_MPa, 1e6,
                          "Supply pressures [MPa], one run each (default 5.17)");
  command->add_option("--duration-s", options->procedure.duration_s, "Record length [s]")->capture_default_str();
  command->add_option("--temperature-degC", options->procedure.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command->add_option("--rate-Hz", options->procedure.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
  command->add_option("--min-spool-mm", options->min_spool_mm,
                      "Smallest opening the operator holds [mm] (default 1.4)");
  command->add_option("--max-spool-mm", options->max_spool_mm, "Largest opening the operator holds [mm] (default 3)");
  command->add_option("--min-hold-s", options->procedure.min_hold_s, "Shortest hold of one opening [s]")
      ->capture_default_str();
  command->add_option("--max-hold-s", options->procedure.max_hold_s, "Longest hold of one opening [s]")
      ->capture_default_str();
  command->add_option("--rvdt-noise-deg", options->rvdt_noise_deg,
                      "RVDT noise, standard deviation [deg] (default 0.05)");
  command->add_option("--lvdt-noise-um", options->lvdt_noise_um,
                      "Cylinder LVDT noise, standard deviation [um] (default 10)");
  return [options] { return RunKinematics(*options, std::cout); };
}

int RunKinematics(const KinematicsCommandOptions& options, std::ostream& out) {
  constexpr double kDegree_rad = std::numbers::pi / 180.0;
  sim::KinematicsOptions procedure = options.procedure;
  options.supply_MPa.ApplyTo(procedure.supply_Pa);
  if (options.min_spool_mm != 0.0) procedure.min_spool_m = options.min_spool_mm * 1e-3;
  if (options.max_spool_mm != 0.0) procedure.max_spool_m = options.max_spool_mm * 1e-3;
  if (options.rvdt_noise_deg >= 0.0) procedure.rvdt_noise_rad = options.rvdt_noise_deg * kDegree_rad;
  if (options.lvdt_noise_um >= 0.0) procedure.cylinder_lvdt_noise_m = options.lvdt_noise_um * 1e-6;
  return valvesim::RunProcedure(
      "kinematics", options.common,
      [&](const sim::SimulationSetup& setup) { return sim::SimulateKinematics(setup, procedure); }, out);
}

}  // namespace valvemap

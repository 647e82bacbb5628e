#include "valvesim/procedure_command.h"

#include <iomanip>
#include <ostream>

#include "common/cli.h"

namespace valvemap::valvesim {

void AddCommonOptions(CLI::App& command, CommonOptions& options) {
  command.add_option("--seed", options.seed, "Noise seed (written into every log)")->capture_default_str();
  command.add_option("-o,--output", options.output_directory, "Directory for the CSV logs (created)")->required();
  command.add_option("--rig", options.rig_path, "Rig description (valvemap/rig/1 JSON); default: the thesis rig")
      ->check(CLI::ExistingFile);
}

void ScaledList::ApplyTo(std::vector<double>& si) const {
  if (display.empty()) return;
  si.clear();
  for (const double value : display) si.push_back(value * scale);
}

void AddScaledList(CLI::App& command, const std::string& name, ScaledList& list, double scale,
                   const std::string& description) {
  list.scale = scale;
  command.add_option(name, list.display, description)->delimiter(',');
}

void AddValveTestOptions(CLI::App& command, ValveTestCommandOptions& options) {
  AddCommonOptions(command, options.common);
  command.add_option("--peak-V", options.triangle.peak_V, "Triangle peak command [V]")->capture_default_str();
  command.add_option("--step-V", options.triangle.step_V, "Command step [V]")->capture_default_str();
  command.add_option("--hold-s", options.triangle.hold_s, "Hold of each step [s]")->capture_default_str();
  command.add_option("--valve-drop-MPa", options.valve_drop_MPa, "Valve pressure drop ps - pt held [MPa] (default 7)");
  command.add_option("--temperature-degC", options.conditions.temperature_degC, "Oil temperature [degC]")
      ->capture_default_str();
  command.add_option("--rate-Hz", options.conditions.sample_rate_Hz, "Sample rate [Hz]")->capture_default_str();
}

int RunProcedure(const std::string& procedure, const CommonOptions& options,
                 const std::function<Expected<std::vector<sim::SimulatedRun>>(const sim::SimulationSetup&)>& simulate,
                 std::ostream& out) {
  const std::string tool = "valvesim " + procedure;
  const Expected<sim::Rig> rig = sim::ReadRig(options.rig_path);
  if (!rig) return cli::ReportError(tool, rig.error());
  sim::SimulationSetup setup{*rig, options.rig_path.empty() ? "default" : options.rig_path, options.seed};
  const Expected<std::vector<sim::SimulatedRun>> runs = simulate(setup);
  if (!runs) return cli::ReportError(tool, runs.error());
  const Expected<std::vector<std::string>> paths = sim::WriteRuns(*runs, options.output_directory);
  if (!paths) return cli::ReportError(tool, paths.error());
  out << tool << ": " << runs->size() << " run(s), seed " << options.seed << ", rig " << setup.rig_source
      << " (simulated data)\n";
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const std::vector<double>& t = (*runs)[i].Values("t");
    out << "  " << (*paths)[i] << "  " << t.size() << " rows, " << std::setprecision(6) << t.back() << " s\n";
  }
  return static_cast<int>(ExitCode::kOk);
}

}  // namespace valvemap::valvesim

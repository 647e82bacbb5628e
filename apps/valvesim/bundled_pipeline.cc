#include "valvesim/bundled_pipeline.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <ostream>
#include <sstream>
#include <vector>

#include "proof/thesis_results.h"
#include "stage/thesis_parameters.h"
#include "sysid/design_command.h"
#include "sysid/static_command.h"
#include "sysid/step_command.h"
#include "valvemap/fit_command.h"
#include "valvemap/zone_command.h"

namespace valvemap::valvesim {
namespace {

// The sorted *.csv files of <data>/<folder> whose names start with `prefix` (the shell's glob).
Expected<std::vector<std::string>> Csv(const std::string& data, const std::string& folder,
                                       const std::string& prefix = "") {
  const std::filesystem::path directory = std::filesystem::path(data) / folder;
  std::error_code error;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".csv" && name.rfind(prefix, 0) == 0) files.push_back(entry.path().string());
  }
  if (error || files.empty()) {
    return BadInput(directory.string() + ": expected the bundled recordings " + prefix + "*.csv (scripts/make-data)");
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> Join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

std::string BundledDataDirectory() { return std::string(VALVEMAP_SOURCE_DIR) + "/data"; }
std::string BundledWorkDirectory() { return std::string(VALVEMAP_SOURCE_DIR) + "/out/loop"; }

Expected<proof::LoopDocuments> RunBundledPipeline(const std::string& data, const std::string& work, bool integrator,
                                                  std::ostream& progress) {
  Expected<std::vector<std::string>> statics = Csv(data, "sim-static");
  if (!statics) return std::unexpected(statics.error());
  Expected<std::vector<std::string>> lowflow = Csv(data, "sim-lowflow");
  if (!lowflow) return std::unexpected(lowflow.error());
  Expected<std::vector<std::string>> sinusoid = Csv(data, "sim-sinusoid");
  if (!sinusoid) return std::unexpected(sinusoid.error());
  Expected<std::vector<std::string>> staircase = Csv(data, "sim-primary", "primary-static_");
  if (!staircase) return std::unexpected(staircase.error());
  Expected<std::vector<std::string>> primary_steps = Csv(data, "sim-primary", "primary-step_");
  if (!primary_steps) return std::unexpected(primary_steps.error());
  Expected<std::vector<std::string>> main_steps = Csv(data, "sim-main");
  if (!main_steps) return std::unexpected(main_steps.error());
  std::error_code error;
  std::filesystem::create_directories(work, error);
  if (error) return BadInput(work + ": cannot create the directory: " + error.message());
  const auto path = [&](const char* name) { return (std::filesystem::path(work) / name).string(); };

  proof::LoopDocuments documents{path("model.json"), path("zone.json"), path("controller.json"), 0.0, ""};
  MapFitCommandOptions fit;
  fit.runs = Join(*statics, *lowflow);
  fit.output.output_path = documents.model_path;
  ZoneCommandOptions zone;
  zone.model_path = documents.model_path;
  zone.runs = Join(*statics, *sinusoid);
  zone.grid = "8x8";
  zone.output.output_path = documents.zone_path;
  StaticCommandOptions primary_static;
  primary_static.files = *staircase;
  primary_static.output_options.output_path = path("primary_static.json");
  StepCommandOptions primary;
  primary.files = *primary_steps;
  primary.gain_law_path = primary_static.output_options.output_path;
  primary.output_options.output_path = path("primary.json");
  StepCommandOptions main;
  main.files = *main_steps;
  main.stage = "main";
  main.primary_path = primary.output_options.output_path;
  main.fix = {"m=" + std::to_string(thesis::kSpoolMass_kg), "k=" + std::to_string(thesis::kSpringRate_N_per_m)};
  main.output_options.output_path = path("main.json");
  StepCommandOptions valve;
  valve.stage = "valve";
  valve.primary_path = primary.output_options.output_path;
  valve.main_path = main.output_options.output_path;
  // scripts/demo: --supply-range-pa 3.45e6,6.89e6, the thesis's spool-test supplies.
  valve.supply_range_Pa = {thesis::kMrcStepSupplies_Pa[0], thesis::kMrcStepSupplies_Pa[2]};
  valve.output_options.output_path = path("plant.json");
  DesignCommandOptions design;
  design.plant_path = valve.output_options.output_path;
  design.design.integrator = integrator;
  design.output.output_path = documents.controller_path;

  const std::vector<std::pair<std::string, std::function<int(std::ostream&)>>> steps = {
      {"valvemap fit (eq 3.8) on sim-static + sim-lowflow", [&](std::ostream& o) { return RunMapFit(fit, o); }},
      {"valvemap zone --grid 8x8 on sim-static + sim-sinusoid", [&](std::ostream& o) { return RunZone(zone, o); }},
      {"sysid static: primary gain law (eq 2.17)", [&](std::ostream& o) { return RunStatic(primary_static, o); }},
      {"sysid step: primary lag (eq 2.19)", [&](std::ostream& o) { return RunStep(primary, o); }},
      {"sysid step --stage main --fix m --fix k (eq 2.34)", [&](std::ostream& o) { return RunStep(main, o); }},
      {"sysid step --stage valve: corner plants (eqs 2.36-2.38)", [&](std::ostream& o) { return RunStep(valve, o); }},
      {std::string("sysid design") + (integrator ? " --integrator" : "") + ": MRC (Sec. 2.3)",
       [&](std::ostream& o) { return RunDesign(design, o); }}};
  for (const auto& [name, run] : steps) {
    progress << "  " << name << "\n";
    std::ostringstream table;  // the step's own table is not the result here
    if (const int code = run(table); code != 0) {
      return BadInput("bundled pipeline: step \"" + name + "\" failed (exit code " + std::to_string(code) + ")");
    }
  }
  return documents;
}

void AddLoopOptions(CLI::App& command, proof::LoopDocuments& documents, std::string& rig_path,
                    std::uint64_t& seed, double& temperature_degC, BundledOptions& options) {
  command.add_option("--model", documents.model_path, "Valve map (valvemap/orifice-model/1)");
  command.add_option("--zone", documents.zone_path, "Zone of confidence (valvemap/zone/1)");
  command.add_option("--controller", documents.controller_path,
                     "Spool controller (valvemap/controller/1, from sysid design)");
  command.add_option("--header", documents.header_path,
                     "Instead of --model/--zone/--controller: the C header valvemap export wrote");
  command.add_option("--meter-out", documents.meter_out_model_path,
                     "The meter-out edge's own map (valvemap fit --edge AT), as given to valvemap export");
  command.add_option("--meter-out-bias", documents.meter_out_bias_m,
                     "Meter-out deadzone bias [m], as given to valvemap export")
      ->capture_default_str();
  command.add_option("--rig", rig_path,
                     "Rig description (valvemap/rig/1); default: the thesis rig. Its arm geometry and piston "
                     "area feed the controller's kinematics (the header carries none)")
      ->check(CLI::ExistingFile);
  command.add_option("--seed", seed, "Noise seed (case i runs on noise stream i)")->capture_default_str();
  command.add_option("--temperature-degC", temperature_degC, "Oil temperature [degC]")->capture_default_str();
  command.add_option("--data", options.data_directory,
                     "Without --model/--controller: the bundled recordings to fit from")
      ->capture_default_str();
  command.add_option("--work", options.work_directory,
                     "Without --model/--controller: where the fitted documents are written")
      ->capture_default_str();
  command.add_flag("--integrator,!--no-integrator", options.integrator,
                   "Without --model/--controller: design the MRC with (default) or without an integrator "
                   "(sysid design --integrator)");
}

Expected<proof::LoopInputs> LoadLoop(const proof::LoopDocuments& documents, const BundledOptions& bundled,
                                     std::ostream& progress) {
  if (!documents.model_path.empty() || !documents.controller_path.empty() || !documents.zone_path.empty() ||
      !documents.header_path.empty()) {
    return proof::ReadLoopParameters(documents);
  }
  progress << "no documents given: fitting, designing and exporting from " << bundled.data_directory << " into "
           << bundled.work_directory << " (scripts/demo's steps)\n";
  Expected<proof::LoopDocuments> fitted =
      RunBundledPipeline(bundled.data_directory, bundled.work_directory, bundled.integrator, progress);
  if (!fitted) return std::unexpected(fitted.error());
  fitted->meter_out_bias_m = documents.meter_out_bias_m;
  fitted->meter_out_model_path = documents.meter_out_model_path;
  return proof::ReadLoopParameters(*fitted);
}

}  // namespace valvemap::valvesim

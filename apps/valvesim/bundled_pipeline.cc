#include "valvesim/bundled_pipeline.h"

#include <filesystem>
#include <ostream>

#include "pipeline/pipeline_run.h"

namespace valvemap::valvesim {

std::string BundledDataDirectory() { return std::string(VALVEMAP_SOURCE_DIR) + "/data"; }
std::string BundledWorkDirectory() { return std::string(VALVEMAP_SOURCE_DIR) + "/out/loop"; }
std::string BundledPipelineDescription() { return BundledDataDirectory() + "/pipeline.toml"; }

Expected<proof::LoopDocuments> RunBundledPipeline(const std::string& data, const std::string& work, bool integrator,
                                                  std::ostream& progress) {
  pipeline::PipelineRunOptions options;
  options.description_path = BundledPipelineDescription();
  options.data_dir = data;
  options.work_dir = work;
  options.show_output = false;  // the steps' tables are not the result here
  if (Expected<regress::Pipeline> run = pipeline::RunPipeline(options, progress); !run) {
    return std::unexpected(run.error());
  }
  const auto path = [&](const char* name) { return (std::filesystem::path(work) / name).string(); };
  proof::LoopDocuments documents;
  documents.model_path = path("model.json");
  documents.zone_path = path("zone.json");
  documents.controller_path = path(integrator ? "controller.json" : "controller_type0.json");
  documents.meter_out_model_path = path("model_meter_out.json");
  documents.meter_out_zone_path = path("zone_meter_out.json");
  return documents;
}

void AddLoopOptions(CLI::App& command, proof::LoopDocuments& documents, std::string& rig_path, std::uint64_t& seed,
                    double& temperature_degC, BundledOptions& options) {
  command.add_option("--model", documents.model_path, "Valve map (valvemap/orifice-model/1)");
  command.add_option("--zone", documents.zone_path, "Zone of confidence (valvemap/zone/1)");
  command.add_option("--controller", documents.controller_path,
                     "Spool controller (valvemap/controller/1, from sysid design)");
  command.add_option("--header", documents.header_path,
                     "Instead of --model/--zone/--controller: the C header valvemap export wrote");
  command.add_option("--meter-out", documents.meter_out_model_path,
                     "The meter-out edge's own map (valvemap fit --edge AT), as given to valvemap export");
  command.add_option("--meter-out-zone", documents.meter_out_zone_path,
                     "The meter-out map's zone of confidence, as given to valvemap export");
  command.add_option("--arm", documents.arm_path,
                     "The arm (valvemap/arm/1, sysid kinematics), as given to valvemap export: the controller's "
                     "kinematics and piston area; without it (and without a header that has one) the rig's");
  command
      .add_option("--meter-out-bias", documents.meter_out_bias_m,
                  "Meter-out deadzone bias [m], as given to valvemap export")
      ->capture_default_str();
  command
      .add_option("--rig", rig_path,
                  "Rig description (valvemap/rig/1) of the simulated plant; default: the thesis rig. Its arm "
                  "geometry and piston area feed the controller's kinematics only when neither --arm nor the "
                  "header gives them")
      ->check(CLI::ExistingFile);
  command.add_option("--seed", seed, "Noise seed (case i runs on noise stream i)")->capture_default_str();
  command.add_option("--temperature-degC", temperature_degC, "Oil temperature [degC]")->capture_default_str();
  command
      .add_option("--data", options.data_directory, "Without --model/--controller: the bundled recordings to fit from")
      ->capture_default_str();
  command
      .add_option("--work", options.work_directory,
                  "Without --model/--controller: where the fitted documents are written")
      ->capture_default_str();
  command.add_flag("--integrator,!--no-integrator", options.integrator,
                   "Without --model/--controller: design the MRC with (default) or without an integrator "
                   "(sysid design --integrator)");
}

Expected<proof::LoopInputs> LoadLoop(const proof::LoopDocuments& documents, const BundledOptions& bundled,
                                     std::ostream& progress) {
  if (!documents.model_path.empty() || !documents.controller_path.empty() || !documents.zone_path.empty() ||
      !documents.header_path.empty() || !documents.meter_out_model_path.empty() ||
      !documents.meter_out_zone_path.empty() || !documents.arm_path.empty()) {
    return proof::ReadLoopParameters(documents);
  }
  progress << "no documents given: running " << BundledPipelineDescription() << " on " << bundled.data_directory
           << " into " << bundled.work_directory << " (scripts/demo's steps)\n";
  Expected<proof::LoopDocuments> fitted =
      RunBundledPipeline(bundled.data_directory, bundled.work_directory, bundled.integrator, progress);
  if (!fitted) return std::unexpected(fitted.error());
  fitted->meter_out_bias_m = documents.meter_out_bias_m;
  return proof::ReadLoopParameters(*fitted);
}

}  // namespace valvemap::valvesim

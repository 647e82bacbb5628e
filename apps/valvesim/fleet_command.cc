#include <filesystem>
#include <iostream>
#include <memory>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "base/provenance.h"
#include "sim/fleet_lot.h"
#include "valvesim/commands.h"

namespace valvemap {
namespace {

constexpr const char* kFleetTool = "valvesim fleet";

}  // namespace

cli::Runner SetupFleetCommand(CLI::App& tool) {
  auto options = std::make_shared<FleetCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "fleet",
      "A production lot: per valve (serial-numbered folder) a static-flow test and a main-stage step, "
      "with manufacturing spread; the out-of-tolerance valves in DIR/truth.json");
  valvesim::AddCommonOptions(*command, options->common);
  command->add_option("--valves", options->lot.valves, "Valves in the lot (1 to 9999)")->capture_default_str();
  command->add_option("--out-of-tolerance", options->lot.out_of_tolerance,
                      "Valves made out of tolerance (default: 3 % of the lot, at least one)");
  return [options] { return RunFleet(*options, std::cout); };
}

int RunFleet(const FleetCommandOptions& options, std::ostream& out) {
  const Expected<sim::Rig> rig = sim::ReadRig(options.common.rig_path);
  if (!rig) return cli::ReportError(kFleetTool, rig.error());
  const Expected<std::vector<sim::FleetValve>> lot = sim::DrawFleet(*rig, options.common.seed, options.lot);
  if (!lot) return cli::ReportError(kFleetTool, lot.error());
  const std::string rig_source = options.common.rig_path.empty() ? "default" : options.common.rig_path;
  if (auto written = sim::WriteFleetRecordings(*lot, rig_source, options.lot, options.common.output_directory);
      !written) {
    return cli::ReportError(kFleetTool, written.error());
  }
  nlohmann::ordered_json truth = sim::FleetTruthDocument(options.common.seed, options.lot, *lot);
  Expected<nlohmann::json> provenance = MakeProvenance(
      kFleetTool, options.common.rig_path.empty() ? std::vector<std::string>{} : std::vector{options.common.rig_path},
      {{"seed", options.common.seed},
       {"valves", options.lot.valves},
       {"out_of_tolerance", options.lot.out_of_tolerance}});
  if (!provenance) return cli::ReportError(kFleetTool, provenance.error());
  truth["provenance"] = *provenance;
  const Expected<std::string> text = SerializeDocument(truth);
  if (!text) return cli::ReportError(kFleetTool, text.error());
  const std::string truth_path = (std::filesystem::path(options.common.output_directory) / "truth.json").string();
  if (auto written = WriteFileAtomically(truth_path, *text); !written)
    return cli::ReportError(kFleetTool, written.error());

  out << kFleetTool << ": " << lot->size() << " valves in " << options.common.output_directory << "/valves, seed "
      << options.common.seed << ", rig " << rig_source << " (simulated data)\n";
  out << "  out of tolerance by construction:";
  for (const auto& entry : truth["out_of_tolerance"]) {
    out << " " << entry["serial"].get<std::string>() << " (" << entry["parameter"].get<std::string>() << ")";
  }
  out << "\n  " << truth_path << "\n";
  return static_cast<int>(ExitCode::kOk);
}

}  // namespace valvemap

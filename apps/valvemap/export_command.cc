#include "valvemap/export_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kExportTool = "valvemap export";

std::string WithUnit(double value, const char* unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g %s", value, unit);
  return text;
}

}  // namespace

int RunExport(const ExportCommandOptions& options, std::ostream& out) {
  if (options.header_path.empty()) {
    return cli::ReportError(kExportTool, {Error::Kind::kUsage, "expected -o FILE for the header"});
  }
  ExportOptions export_options = options.export_options;
  if (options.adapt) {
    Expected<double> bound = ParseFraction(options.adapt_bound, "--adapt-bound");
    if (!bound) return cli::ReportError(kExportTool, bound.error());
    export_options.adaptation = options.adaptation;
    export_options.adaptation->bound = *bound;
  }
  Expected<ExportResult> result = ExportController(export_options);
  if (!result) return cli::ReportError(kExportTool, result.error());
  const RuntimeParameters& p = result->parameters;
  if (result->reused_meter_in_map) {
    std::cerr << kExportTool << ": warning: no --meter-out model: the meter-out edge (A->T) reuses the meter-in map "
              << "(thesis Sec. 5.3) with a bias of " << WithUnit(p.metering.meter_out_bias_m, "m")
              << "; fit the retraction runs with valvemap fit --edge AT and give --meter-out\n";
  }
  if (p.monotone_branch_cut) {
    std::cerr << kExportTool << ": warning: the map's flow rises with the opening only on "
              << WithUnit(p.map.spool_min_m, "m") << " .. " << WithUnit(p.map.spool_max_m, "m") << " of 0 .. "
              << WithUnit(p.map.domain.x_max_m, "m") << " (data from " << WithUnit(p.map.domain.x_min_m, "m")
              << "); the inverse is limited to that branch\n";
  }
  if (Expected<void> written = WriteFileAtomically(options.header_path, result->header); !written) {
    return cli::ReportError(kExportTool, written.error());
  }
  if (!options.golden_path.empty()) {
    if (Expected<void> written = WriteFileAtomically(options.golden_path, result->golden); !written) {
      return cli::ReportError(kExportTool, written.error());
    }
  }
  const int vertices = p.zone ? [&] {
    int n = 0;
    for (int i = 0; i < p.zone->ring_total; ++i) n += p.zone->ring_count[i];
    return n;
  }() : 0;
  if (options.json) {
    nlohmann::ordered_json document;
    document["schema"] = SchemaName("export", 1);
    document["provenance"] = result->provenance;
    document["header"] = options.header_path;
    document["golden"] =
        options.golden_path.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(options.golden_path);
    document["prefix"] = options.export_options.prefix;
    document["spool_max_m"] = p.map.spool_max_m;
    document["monotone_branch_cut"] = p.monotone_branch_cut;
    document["first_order_gain_Pa05_per_m2"] = p.first_order.gain_Pa05_per_m2;
    document["zone_vertices"] = vertices;
    document["has_spool_controller"] = p.spool_controller.has_value();
    document["meter_out_own_map"] = !result->reused_meter_in_map;
    document["meter_out_spool_max_m"] = p.metering.meter_out.spool_max_m;
    document["meter_out_bias_m"] = p.metering.meter_out_bias_m;
    document["meter_out_deadzone_m"] =
        result->meter_out_deadzone_m ? nlohmann::ordered_json(*result->meter_out_deadzone_m) : nlohmann::ordered_json();
    document["meter_out_own_zone"] = p.zone_meter_out.has_value();
    document["has_arm"] = p.arm.has_value();
    document["map_update"] = p.map_update
                                 ? nlohmann::ordered_json{{"bound", p.map_update->bound},
                                                          {"forgetting", p.map_update->forgetting},
                                                          {"covariance_initial", p.map_update->covariance_initial},
                                                          {"covariance_max", p.map_update->covariance_max},
                                                          {"common_drift", p.map_update->common_drift},
                                                          {"steady_window_s", p.steady_flow->window_s},
                                                          {"steady_tolerance", p.steady_flow->tolerance}}
                                 : nlohmann::ordered_json();
    Expected<std::string> text = SerializeDocument(document);
    if (!text) return cli::ReportError(kExportTool, text.error());
    out << *text;
    return 0;
  }
  out << "header            " << options.header_path << " (prefix " << options.export_options.prefix << "_)\n";
  if (!options.golden_path.empty()) out << "golden vectors    " << options.golden_path << "\n";
  out << "map               openings " << WithUnit(p.map.spool_min_m, "m") << " .. " << WithUnit(p.map.spool_max_m, "m")
      << (p.monotone_branch_cut ? " (the monotone branch)" : "") << "\n"
      << "meter-out         "
      << (result->reused_meter_in_map ? std::string("the meter-in map (no --meter-out)")
                                      : "own map (" + options.export_options.meter_out_model_path + "), openings " +
                                            WithUnit(p.metering.meter_out.spool_min_m, "m") + " .. " +
                                            WithUnit(p.metering.meter_out.spool_max_m, "m"))
      << ", bias " << WithUnit(p.metering.meter_out_bias_m, "m")
      << (result->meter_out_deadzone_m ? " (its deadzone " + WithUnit(*result->meter_out_deadzone_m, "m") + " +- " +
                                             WithUnit(*result->meter_out_deadzone_stderr_m, "m") + " is inside the map)"
                                       : std::string())
      << "\n"
      << "first-order gain  " << WithUnit(p.first_order.gain_Pa05_per_m2, "Pa^0.5/m^2")
      << " (deadbeat at the largest K of the domain)\n"
      << "zone              "
      << (p.zone ? std::to_string(p.zone->ring_total) + " polygons, " + std::to_string(vertices) + " vertices"
                 : std::string("none"))
      << (p.zone_meter_out ? "; meter-out: its own (" + options.export_options.meter_out_zone_path + ")"
                           : std::string(p.zone ? "; serves the meter-out edge too" : ""))
      << "\n"
      << "spool controller  " << (p.spool_controller ? "yes" : "none") << "\n"
      << "arm               "
      << (p.arm ? "l_BC " + WithUnit(p.arm->l_bc_m, "m") + ", l_AC " + WithUnit(p.arm->l_ac_m, "m") + ", offset " +
                      WithUnit(p.arm->theta_offset_rad, "rad") + ", range " + WithUnit(p.arm->theta_min_rad, "rad") +
                      " .. " + WithUnit(p.arm->theta_max_rad, "rad") + ", piston area " +
                      WithUnit(p.arm->piston_area_m2, "m^2") + " (" + options.export_options.arm_path + ")"
                : std::string("none (the controller build supplies vm_arm)"))
      << "\n"
      << "map update        "
      << (p.map_update ? "bound " + WithUnit(100.0 * p.map_update->bound, "%") + ", forgetting " +
                             WithUnit(p.map_update->forgetting, "(lambda)") + ", common drift " +
                             WithUnit(p.map_update->common_drift, "per update") + ", steady " +
                             WithUnit(p.steady_flow->window_s, "s") + " within " +
                             WithUnit(100.0 * p.steady_flow->tolerance, "%")
                       : std::string("none (--adapt)"))
      << "\n"
      << "compile: cc -std=c99 -I<valvemap>/include/valvemap -I"
      << "<dir of the header> your_controller.c "
      << "-lvalvemap_runtime -lm (or find_package(valvemap) and link valvemap::runtime)\n";
  return 0;
}

cli::Runner SetupExportCommand(CLI::App& tool) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("export", "C header for the runtime (map, zone, controller) and golden vectors");
  command->add_option("MODEL", options->export_options.model_path, "Valve map (valvemap/orifice-model/1)")->required();
  command->add_option("--zone", options->export_options.zone_path, "Zone of confidence (valvemap/zone/1)");
  command->add_option("--controller", options->export_options.controller_path,
                      "Spool controller (valvemap/controller/1, from sysid design)");
  command->add_option("--main-stage", options->export_options.main_stage_path,
                      "Main-stage document (sysid step --stage main --travel): its identified spool travel caps the "
                      "controller's command limit");
  command->add_option("--prefix", options->export_options.prefix, "Symbol prefix (a C identifier)")
      ->capture_default_str();
  command->add_option("--meter-out", options->export_options.meter_out_model_path,
                      "The meter-out edge's own map (valvemap fit --edge AT on retraction runs) for "
                      "vm_metering.meter_out; without it meter-out reuses the meter-in map (a warning)");
  command->add_option("--meter-out-zone", options->export_options.meter_out_zone_path,
                      "The meter-out map's zone of confidence (valvemap zone on it and the retraction runs), "
                      "checked when the actuator retracts; without it the meter-in zone serves both edges");
  command
      ->add_option("--meter-out-bias", options->export_options.meter_out_bias_m,
                   "Meter-out deadzone bias added to the opening [m] (thesis Sec. 5.3); with the "
                   "meter-out edge's own map its deadzone is in the map, so 0 unless overridden")
      ->capture_default_str();
  command->add_option("--arm", options->export_options.arm_path,
                      "The arm (valvemap/arm/1, sysid kinematics): writes vm_arm (geometry, range, piston area)");
  command->add_flag("--adapt", options->adapt,
                    "Write the online map update's settings (vm_map_update_config, vm_steady_flow_gate) into the "
                    "header: recursive least squares on C1, C2, C4, C5 with the exponents held (thesis future work 3)");
  command
      ->add_option("--adapt-bound", options->adapt_bound,
                   "With --adapt: largest excursion of each adapted coefficient from the exported map, as a "
                   "percentage (20%) or a fraction (0.2)")
      ->capture_default_str();
  command
      ->add_option("--forgetting", options->adaptation.forgetting,
                   "With --adapt: forgetting factor lambda in (0, 1], a memory of 1 / (1 - lambda) updates")
      ->capture_default_str();
  command
      ->add_option("--covariance-initial", options->adaptation.covariance_initial,
                   "With --adapt: initial covariance of C_i / C_i(exported)")
      ->capture_default_str();
  command
      ->add_option("--covariance-max", options->adaptation.covariance_max,
                   "With --adapt: bound on the covariance's trace (no wind-up), >= 4 x the initial")
      ->capture_default_str();
  command
      ->add_option("--common-drift", options->adaptation.common_drift,
                   "With --adapt: the ratios' common random walk per update (P += q 1 1'): the flow gain's drift")
      ->capture_default_str();
  command
      ->add_option("--steady-window-s", options->adaptation.steady_window_s,
                   "With --adapt: opening and flow estimate must hold this long before a point is used [s]")
      ->capture_default_str();
  command
      ->add_option("--steady-tolerance", options->adaptation.steady_tolerance,
                   "With --adapt: ... within this fraction of their running means")
      ->capture_default_str();
  command->add_option("-o,--output", options->header_path, "The header to write (atomically)")->required();
  command->add_option("--golden", options->golden_path, "Also write the golden vectors here");
  command->add_flag("--json", options->json, "Print the summary as JSON on stdout");
  return [options] { return RunExport(*options, std::cout); };
}

}  // namespace valvemap

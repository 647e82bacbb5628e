// `valvemap export`: the valve map, zone and controller documents -> the generated C header
// (export/c_header.h) and the golden vectors (export/golden_vectors.h).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "export/map_adaptation.h"
#include "export/runtime_parameters.h"

namespace valvemap {

struct ExportOptions {
  std::string model_path;       // valvemap/orifice-model/1 (required)
  std::string zone_path;        // valvemap/zone/1 (optional)
  std::string controller_path;  // valvemap/controller/1 (optional)
  // valvemap/main-stage/1 (optional): its identified spool travel (spool_limit_m) caps the
  // controller's command limit below the map's monotone opening range.
  std::string main_stage_path;
  std::string prefix = "valve";  // symbol prefix, a C identifier
  // The meter-out edge's own map (valvemap fit --edge AT; optional): without it the meter-out
  // edge reuses the meter-in map (thesis Sec. 5.3), and reused_meter_in_map says so.
  std::string meter_out_model_path;
  // The zone of the meter-out map (valvemap zone on it and the retraction runs; optional): checked
  // when the actuator retracts. Without it the meter-in map's zone serves both edges.
  std::string meter_out_zone_path;
  double meter_out_bias_m = 0.0;
  // The arm (valvemap/arm/1, sysid kinematics; optional): its geometry, range and piston area
  // into the header's vm_arm, so the controller needs no hand-typed machine numbers.
  std::string arm_path;
  // The online map update's parameters (--adapt); absent: the header holds none.
  std::optional<MapAdaptationOptions> adaptation;

  // kUsage error naming the bad field (prefix, adaptation).
  Expected<void> Validate() const;
};

// The documents an export (or the closed loop, lib/proof) reads, and the runtime structs made
// from them: the header's contents.
struct ExportDocuments {
  ModifiedOrifice model;      // meter-in map
  ModifiedOrifice meter_out;  // the meter-out map: its own, or `model`
  std::optional<ExportZone> zone;
  std::optional<ControllerParameters> controller;
  RuntimeParameters parameters;
  std::vector<std::string> inputs;  // the files read, in order
  bool reused_meter_in_map = true;  // meter-out without a map of its own
  // The meter-out model's deadzone (its document's deadzone.opening_m / stderr_m), when it has one.
  std::optional<double> meter_out_deadzone_m, meter_out_deadzone_stderr_m;
};

// Reads the documents `options` names and makes the runtime structs. kBadInput naming the file
// for an unreadable or malformed document.
Expected<ExportDocuments> ReadExportDocuments(const ExportOptions& options);

struct ExportResult {
  RuntimeParameters parameters;
  std::string header;
  std::string golden;
  nlohmann::json provenance;        // tool, version, inputs with SHA-256, options, date
  bool reused_meter_in_map = true;  // meter-out without a map of its own
  // The meter-out model's deadzone (its document's deadzone.opening_m / stderr_m, when
  // estimated): inside its map, reported, not added as a bias.
  std::optional<double> meter_out_deadzone_m, meter_out_deadzone_stderr_m;
};

// Reads the documents and generates both texts. kUsage for a prefix that is not a C
// identifier; kBadInput (naming the file) for unreadable or malformed documents.
Expected<ExportResult> ExportController(const ExportOptions& options);

}  // namespace valvemap

// `valvemap export`: the valve map, zone and controller documents -> the generated C header
// (export/c_header.h) and the golden vectors (export/golden_vectors.h).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/error.h"
#include "export/runtime_parameters.h"

namespace valvemap {

struct ExportOptions {
  std::string model_path;       // valvemap/orifice-model/1 (required)
  std::string zone_path;        // valvemap/zone/1 (optional)
  std::string controller_path;  // valvemap/controller/1 (optional)
  std::string prefix = "valve"; // symbol prefix, a C identifier
  // The meter-out edge's own map (valvemap fit --edge AT; optional): without it the meter-out
  // edge reuses the meter-in map (thesis Sec. 5.3), and reused_meter_in_map says so.
  std::string meter_out_model_path;
  double meter_out_bias_m = 0.0;
};

struct ExportResult {
  RuntimeParameters parameters;
  std::string header;
  std::string golden;
  nlohmann::json provenance;  // tool, version, inputs with SHA-256, options, date
  bool reused_meter_in_map = true;  // meter-out without a map of its own
  // The meter-out model's deadzone (its document's deadzone.opening_m / stderr_m, when
  // estimated): inside its map, reported, not added as a bias.
  std::optional<double> meter_out_deadzone_m, meter_out_deadzone_stderr_m;
};

// Reads the documents and generates both texts. kUsage for a prefix that is not a C
// identifier; kBadInput (naming the file) for unreadable or malformed documents.
Expected<ExportResult> ExportController(const ExportOptions& options);

}  // namespace valvemap

#include "export/export_artifacts.h"

#include "base/provenance.h"
#include "export/c_header.h"
#include "export/golden_vectors.h"
#include "orifice/orifice_model_file.h"

namespace valvemap {

Expected<ExportResult> ExportController(const ExportOptions& options) {
  if (!IsCIdentifier(options.prefix)) {
    return UsageError("--prefix: expected a C identifier (letters, digits, _), got \"" + options.prefix + "\"");
  }
  Expected<OrificeModelFile> model = ReadOrificeModel(options.model_path);
  if (!model) return std::unexpected(model.error());
  std::vector<std::string> inputs = {options.model_path};
  std::optional<ExportZone> zone;
  if (!options.zone_path.empty()) {
    Expected<ExportZone> read = ReadExportZone(options.zone_path);
    if (!read) return std::unexpected(read.error());
    zone = *read;
    inputs.push_back(options.zone_path);
  }
  std::optional<ControllerParameters> controller;
  if (!options.controller_path.empty()) {
    Expected<ControllerParameters> read = ReadControllerParameters(options.controller_path);
    if (!read) return std::unexpected(read.error());
    controller = *read;
    inputs.push_back(options.controller_path);
  }
  Expected<RuntimeParameters> parameters =
      MakeRuntimeParameters(model->model, zone, controller, options.meter_out_bias_m);
  if (!parameters) return std::unexpected(parameters.error());
  ModifiedOrifice meter_out = model->model;
  nlohmann::ordered_json meter_out_document;
  nlohmann::json provenance_options = {{"prefix", options.prefix}, {"meter_out_bias_m", options.meter_out_bias_m}};
  if (!options.meter_out_model_path.empty()) {
    Expected<OrificeModelFile> read = ReadOrificeModel(options.meter_out_model_path);
    if (!read) return std::unexpected(read.error());
    if (Expected<void> set = SetMeterOutMap(read->model, &*parameters); !set) {
      return BadInput(options.meter_out_model_path + ": " + set.error().message);
    }
    meter_out = read->model;
    meter_out_document = read->document;
    inputs.push_back(options.meter_out_model_path);
    provenance_options["meter_out"] = options.meter_out_model_path;
  }
  Expected<nlohmann::json> provenance = MakeProvenance("valvemap export", inputs, provenance_options);
  if (!provenance) return std::unexpected(provenance.error());
  ExportResult result;
  result.parameters = *parameters;
  result.provenance = *provenance;
  result.reused_meter_in_map = options.meter_out_model_path.empty();
  const auto deadzone = meter_out_document.find("deadzone");
  if (deadzone != meter_out_document.end() && deadzone->is_object() && deadzone->contains("opening_m") &&
      (*deadzone)["opening_m"].is_number() && deadzone->contains("stderr_m") && (*deadzone)["stderr_m"].is_number()) {
    result.meter_out_deadzone_m = (*deadzone)["opening_m"].get<double>();
    result.meter_out_deadzone_stderr_m = (*deadzone)["stderr_m"].get<double>();
  }
  result.header = CHeaderText(result.parameters, options.prefix, result.provenance);
  result.golden = GoldenVectorsText(model->model, meter_out, result.parameters, zone, controller, result.provenance);
  return result;
}

}  // namespace valvemap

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
  Expected<nlohmann::json> provenance = MakeProvenance(
      "valvemap export", inputs, {{"prefix", options.prefix}, {"meter_out_bias_m", options.meter_out_bias_m}});
  if (!provenance) return std::unexpected(provenance.error());
  ExportResult result;
  result.parameters = *parameters;
  result.provenance = *provenance;
  result.header = CHeaderText(result.parameters, options.prefix, result.provenance);
  result.golden = GoldenVectorsText(model->model, result.parameters, zone, controller, result.provenance);
  return result;
}

}  // namespace valvemap

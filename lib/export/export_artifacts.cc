#include "export/export_artifacts.h"

#include <algorithm>

#include "base/provenance.h"
#include "export/c_header.h"
#include "export/golden_vectors.h"
#include "export/reversal_lead.h"
#include "orifice/orifice_model_file.h"
#include "stage/stage_documents.h"

namespace valvemap {

Expected<void> ExportOptions::Validate() const {
  if (!IsCIdentifier(prefix)) {
    return UsageError("--prefix: expected a C identifier (letters, digits, _), got \"" + prefix + "\"");
  }
  if (adaptation) return adaptation->Validate();
  return {};
}

Expected<ExportDocuments> ReadExportDocuments(const ExportOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  ExportDocuments d;
  Expected<OrificeModelFile> model = ReadOrificeModel(options.model_path);
  if (!model) return std::unexpected(model.error());
  d.model = d.meter_out = model->model;
  d.inputs = {options.model_path};
  if (!options.zone_path.empty()) {
    Expected<ExportZone> read = ReadExportZone(options.zone_path);
    if (!read) return std::unexpected(read.error());
    d.zone = *read;
    d.inputs.push_back(options.zone_path);
  }
  if (!options.controller_path.empty()) {
    Expected<ControllerParameters> read = ReadControllerParameters(options.controller_path);
    if (!read) return std::unexpected(read.error());
    d.controller = *read;
    d.inputs.push_back(options.controller_path);
  }
  Expected<RuntimeParameters> parameters =
      MakeRuntimeParameters(d.model, d.zone, d.controller, options.meter_out_bias_m);
  if (!parameters) return std::unexpected(parameters.error());
  d.parameters = *parameters;
  if (!options.main_stage_path.empty()) {
    Expected<MainStageModel> main = ReadMainStage(options.main_stage_path);
    if (!main) return std::unexpected(main.error());
    d.inputs.push_back(options.main_stage_path);
    if (d.parameters.spool_controller && main->spool_limit_m > 0.0) {  // 0: the travel was not identified
      vm_real& limit = d.parameters.spool_controller->command_limit_m;
      limit = std::min(limit, static_cast<vm_real>(main->spool_limit_m));
    }
  }
  if (!options.arm_path.empty()) {
    Expected<ArmDocument> arm = ReadArmDocument(options.arm_path);
    if (!arm) return std::unexpected(arm.error());
    d.parameters.arm = RuntimeArm(*arm);
    d.inputs.push_back(options.arm_path);
  }
  if (!options.meter_out_model_path.empty()) {
    Expected<OrificeModelFile> read = ReadOrificeModel(options.meter_out_model_path);
    if (!read) return std::unexpected(read.error());
    if (Expected<void> set = SetMeterOutMap(read->model, &d.parameters); !set) {
      return BadInput(options.meter_out_model_path + ": " + set.error().message);
    }
    d.meter_out = read->model;
    d.reused_meter_in_map = false;
    d.inputs.push_back(options.meter_out_model_path);
    const auto deadzone = read->document.find("deadzone");
    if (deadzone != read->document.end() && deadzone->is_object() && deadzone->contains("opening_m") &&
        (*deadzone)["opening_m"].is_number() && deadzone->contains("stderr_m") && (*deadzone)["stderr_m"].is_number()) {
      d.meter_out_deadzone_m = (*deadzone)["opening_m"].get<double>();
      d.meter_out_deadzone_stderr_m = (*deadzone)["stderr_m"].get<double>();
    }
  }
  if (!options.meter_out_zone_path.empty()) {
    Expected<ExportZone> read = ReadExportZone(options.meter_out_zone_path);
    if (!read) return std::unexpected(read.error());
    SetMeterOutZone(*read, &d.parameters);
    d.inputs.push_back(options.meter_out_zone_path);
  }
  if (options.adaptation) {
    // The runtime refuses to start from a map it could not hold to (a zero coefficient, a
    // domain without pressure or flow range): say so now, not on the target.
    const vm_map_update_config config = options.adaptation->Config();
    for (const vm_valve_map* map : {&d.parameters.metering.meter_in, &d.parameters.metering.meter_out}) {
      vm_map_update_state state;
      if (vm_map_update_init(&state, map, &config) != VM_OK) {
        return BadInput((map == &d.parameters.metering.meter_in ? options.model_path : options.meter_out_model_path) +
                        ": the online map update cannot start from this map (it needs C1, C2, C4, C5 nonzero, "
                        "a domain with dP_min > 0 and Q_max > 0, and the flow rising with the opening)");
      }
    }
    d.parameters.map_update = config;
    d.parameters.steady_flow = options.adaptation->Gate();
  }
  // With both edges' maps in place: how far ahead a reversal starts across the overlap.
  if (d.controller && d.controller->slew_rate_m_per_s) {
    d.parameters.reversal_lead_s = ReversalLead_s(d.parameters.metering, *d.controller->slew_rate_m_per_s);
  }
  return d;
}

Expected<ExportResult> ExportController(const ExportOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  Expected<ExportDocuments> d = ReadExportDocuments(options);
  if (!d) return std::unexpected(d.error());
  nlohmann::json provenance_options = {{"prefix", options.prefix}, {"meter_out_bias_m", options.meter_out_bias_m}};
  if (!options.meter_out_model_path.empty()) provenance_options["meter_out"] = options.meter_out_model_path;
  if (!options.meter_out_zone_path.empty()) provenance_options["meter_out_zone"] = options.meter_out_zone_path;
  if (const std::optional<MapAdaptationOptions>& a = options.adaptation) {
    provenance_options["adapt"] = {{"bound", a->bound},
                                   {"forgetting", a->forgetting},
                                   {"covariance_initial", a->covariance_initial},
                                   {"covariance_max", a->covariance_max},
                                   {"common_drift", a->common_drift},
                                   {"steady_window_s", a->steady_window_s},
                                   {"steady_tolerance", a->steady_tolerance}};
  }
  Expected<nlohmann::json> provenance = MakeProvenance("valvemap export", d->inputs, provenance_options);
  if (!provenance) return std::unexpected(provenance.error());
  ExportResult result;
  result.parameters = d->parameters;
  result.provenance = *provenance;
  result.reused_meter_in_map = d->reused_meter_in_map;
  result.meter_out_deadzone_m = d->meter_out_deadzone_m;
  result.meter_out_deadzone_stderr_m = d->meter_out_deadzone_stderr_m;
  result.header = CHeaderText(result.parameters, options.prefix, result.provenance);
  result.golden =
      GoldenVectorsText(d->model, d->meter_out, result.parameters, d->zone, d->controller, result.provenance);
  return result;
}

}  // namespace valvemap

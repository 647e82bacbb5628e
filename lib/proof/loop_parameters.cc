#include "proof/loop_parameters.h"

#include <cmath>
#include <numbers>

#include "design/controller_document.h"
#include "kinematics/arm_kinematics.h"
#include "orifice/orifice_model_file.h"
#include "proof/header_reader.h"
#include "stage/lti_simulation.h"

namespace valvemap::proof {

Expected<LoopInputs> ReadLoopParameters(const LoopDocuments& documents) {
  if (!documents.header_path.empty()) {
    if (!documents.model_path.empty() || !documents.zone_path.empty() || !documents.controller_path.empty() ||
        !documents.meter_out_model_path.empty()) {
      return UsageError("--header: expected either the header or the documents (--model, --zone, --controller, --meter-out)");
    }
    Expected<RuntimeParameters> read = ReadExportedHeader(documents.header_path);
    if (!read) return std::unexpected(read.error());
    if (!read->spool_controller) {
      return BadInput(documents.header_path + ": expected a spool controller in the header (valvemap export --controller)");
    }
    return LoopInputs{*read, {documents.header_path}, "header     " + documents.header_path + "\n\n"};
  }
  if (documents.model_path.empty()) return UsageError("expected --model FILE (valvemap/orifice-model/1)");
  if (documents.controller_path.empty()) return UsageError("expected --controller FILE (valvemap/controller/1)");
  Expected<OrificeModelFile> model = ReadOrificeModel(documents.model_path);
  if (!model) return std::unexpected(model.error());
  std::optional<ExportZone> zone;
  if (!documents.zone_path.empty()) {
    Expected<ExportZone> read = ReadExportZone(documents.zone_path);
    if (!read) return std::unexpected(read.error());
    zone = *read;
  }
  Expected<ControllerParameters> controller = ReadControllerParameters(documents.controller_path);
  if (!controller) return std::unexpected(controller.error());
  Expected<RuntimeParameters> parameters =
      MakeRuntimeParameters(model->model, zone, *controller, documents.meter_out_bias_m);
  if (!parameters) return std::unexpected(parameters.error());
  LoopInputs inputs{*parameters, {documents.model_path}, "map        " + documents.model_path + "\n"};
  if (!documents.meter_out_model_path.empty()) {
    Expected<OrificeModelFile> meter_out = ReadOrificeModel(documents.meter_out_model_path);
    if (!meter_out) return std::unexpected(meter_out.error());
    if (Expected<void> set = SetMeterOutMap(meter_out->model, &inputs.parameters); !set) {
      return BadInput(documents.meter_out_model_path + ": " + set.error().message);
    }
    inputs.input_files.push_back(documents.meter_out_model_path);
    inputs.banner += "meter-out  " + documents.meter_out_model_path + "\n";
  }
  if (!documents.zone_path.empty()) {
    inputs.input_files.push_back(documents.zone_path);
    inputs.banner += "zone       " + documents.zone_path + "\n";
  } else {
    inputs.banner += "zone       none: every operating point counts as out of zone\n";
  }
  inputs.input_files.push_back(documents.controller_path);
  inputs.banner += "controller " + documents.controller_path + "\n\n";
  return inputs;
}

vm_arm ArmFromRig(const sim::Rig& rig) {
  const ArmGeometry& g = rig.arm.geometry;
  vm_arm arm{};
  arm.l_bc_m = CombinedLinkLength<double>(g);
  arm.l_ac_m = g.l_ca_m;
  arm.theta_offset_rad = std::atan(g.l_bd_m / g.l_dc_m);
  arm.theta_min_rad = g.theta_min_rad;
  arm.theta_max_rad = g.theta_max_rad;
  arm.piston_area_m2 = 0.25 * std::numbers::pi * rig.cylinder.bore_m * rig.cylinder.bore_m;
  return arm;
}

vm_feedforward_controller MakeFeedforwardController(const RuntimeParameters& parameters, const sim::Rig& rig) {
  VALVEMAP_CHECK(parameters.spool_controller.has_value());
  vm_feedforward_controller c{};
  c.arm = ArmFromRig(rig);
  c.metering = parameters.metering;
  if (parameters.zone) {
    c.zone = *parameters.zone;
  } else {
    c.zone.empty = 1;
  }
  c.spool = *parameters.spool_controller;
  c.preview_s = parameters.preview_s;
  return c;
}

vm_spool_controller WithReferenceModel(const vm_spool_controller& controller, const TransferFunction& reference) {
  VALVEMAP_CHECK(reference.order() == 2 && reference.numerator.size() == 1);
  const DiscreteSystem d = DiscretiseZoh(reference, controller.period_s);
  vm_spool_controller c = controller;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) c.a[i][j] = d.phi(i, j);
    c.b[i] = d.gamma_late(i);
    c.c[i] = d.c(i);
  }
  return c;
}

}  // namespace valvemap::proof

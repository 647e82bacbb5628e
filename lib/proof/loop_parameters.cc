#include "proof/loop_parameters.h"

#include <cmath>
#include <numbers>

#include "design/controller_document.h"
#include "export/export_artifacts.h"
#include "kinematics/arm_kinematics.h"
#include "proof/header_reader.h"
#include "stage/lti_simulation.h"

namespace valvemap::proof {

Expected<LoopInputs> ReadLoopParameters(const LoopDocuments& documents) {
  if (!documents.header_path.empty()) {
    if (!documents.model_path.empty() || !documents.zone_path.empty() || !documents.controller_path.empty() ||
        !documents.meter_out_model_path.empty() || !documents.arm_path.empty()) {
      return UsageError(
          "--header: expected either the header or the documents (--model, --zone, --controller, --meter-out, --arm)");
    }
    Expected<RuntimeParameters> read = ReadExportedHeader(documents.header_path);
    if (!read) return std::unexpected(read.error());
    if (!read->spool_controller) {
      return BadInput(documents.header_path +
                      ": expected a spool controller in the header (valvemap export --controller)");
    }
    return LoopInputs{
        *read,
        {documents.header_path},
        "header     " + documents.header_path + "\n" +
            (read->arm ? "arm        the header's\n\n" : "arm        the rig's (the header has none)\n\n")};
  }
  if (documents.model_path.empty()) return UsageError("expected --model FILE (valvemap/orifice-model/1)");
  if (documents.controller_path.empty()) return UsageError("expected --controller FILE (valvemap/controller/1)");
  ExportOptions options;
  options.model_path = documents.model_path;
  options.zone_path = documents.zone_path;
  options.controller_path = documents.controller_path;
  options.meter_out_model_path = documents.meter_out_model_path;
  options.meter_out_zone_path = documents.meter_out_zone_path;
  options.meter_out_bias_m = documents.meter_out_bias_m;
  options.arm_path = documents.arm_path;
  Expected<ExportDocuments> read = ReadExportDocuments(options);
  if (!read) return std::unexpected(read.error());
  LoopInputs inputs{read->parameters, read->inputs, "map        " + documents.model_path + "\n"};
  if (!documents.meter_out_model_path.empty()) inputs.banner += "meter-out  " + documents.meter_out_model_path + "\n";
  inputs.banner += documents.zone_path.empty() ? "zone       none: every operating point counts as out of zone\n"
                                               : "zone       " + documents.zone_path + "\n";
  if (!documents.meter_out_zone_path.empty()) inputs.banner += "zone out   " + documents.meter_out_zone_path + "\n";
  inputs.banner += "controller " + documents.controller_path + "\n";
  inputs.banner +=
      documents.arm_path.empty() ? "arm        the rig's\n\n" : "arm        " + documents.arm_path + "\n\n";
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
  c.arm = parameters.arm ? *parameters.arm : ArmFromRig(rig);
  c.metering = parameters.metering;
  if (parameters.zone) {
    c.zone = *parameters.zone;
  } else {
    c.zone.empty = 1;
  }
  c.zone_meter_out = parameters.zone_meter_out ? *parameters.zone_meter_out : c.zone;
  c.spool = *parameters.spool_controller;
  c.preview_s = parameters.preview_s;
  c.reversal_lead_s = parameters.reversal_lead_s;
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

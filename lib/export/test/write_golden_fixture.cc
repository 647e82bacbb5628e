// Writes the inputs of the golden-vector test into a folder - the thesis's optimised valve map
// (Sec. 3.2.3) for meter-in and a variant of it as the meter-out edge's own map, a zone in (dP, Q) with two parts and a
// rectangle, the controller designed for the thesis's corner plants (Sec. 2.3), an arm (Ch. 4) - and exports the header
// and golden vectors from them with the library behind `valvemap export`, exactly as the command does.
//   write_golden_fixture OUT_DIR PREFIX
#include <cmath>
#include <cstdio>
#include <string>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "design/controller_design.h"
#include "design/controller_document.h"
#include "export/export_artifacts.h"
#include "kinematics/arm_document.h"
#include "kinematics/arm_kinematics.h"
#include "orifice/orifice_model_file.h"
#include "runtime/test/runtime_fixture.h"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "write_golden_fixture: %s\n", message.c_str());
  return 1;
}

bool Write(const std::string& path, const nlohmann::ordered_json& document) {
  const auto text = valvemap::SerializeDocument(document);
  return text && valvemap::WriteFileAtomically(path, *text);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace valvemap;
  if (argc != 3) return Fail("usage: write_golden_fixture OUT_DIR PREFIX");
  const std::string dir = argv[1];
  const ModifiedOrifice model = testing::ThesisOrifice();
  if (!Write(dir + "/model.json", OrificeModelDocument(model))) return Fail("cannot write model.json");
  // A meter-out edge of its own (branch negative, on |x|): weaker intercept, another domain, so
  // that the golden vectors tell the two maps apart.
  ModifiedOrifice meter_out = model;
  meter_out.c[3] *= 0.8;
  meter_out.c[4] *= 0.7;
  meter_out.branch = OrificeBranch::kNegative;
  meter_out.domain = {1.2e-3, 3.5e-3, 0.3e6, 5.0e6, 1.0e-5, 4.0e-4};
  if (!Write(dir + "/model_at.json", OrificeModelDocument(meter_out))) return Fail("cannot write model_at.json");

  // Two parts: a pentagon over mid pressures and flows, a triangle at high pressure; the
  // rectangle inside the pentagon.
  nlohmann::ordered_json zone;
  zone["schema"] = SchemaName("zone", 1);
  zone["axes"] = {"dp_Pa", "q_m3_per_s"};
  zone["empty"] = false;
  zone["polygons"] = {{{1.0e6, 0.5e-4}, {4.0e6, 0.5e-4}, {5.0e6, 2.5e-4}, {3.0e6, 4.0e-4}, {1.2e6, 3.0e-4}},
                      {{6.0e6, 1.0e-4}, {9.0e6, 1.0e-4}, {7.5e6, 3.5e-4}}};
  zone["polygon"] = zone["polygons"][0];
  zone["rectangle"] = {{"min", {1.5e6, 1.0e-4}}, {"max", {3.5e6, 2.5e-4}}};
  if (!Write(dir + "/zone.json", zone)) return Fail("cannot write zone.json");

  const std::vector<double> denominator(std::begin(thesis::kCornerDenominator), std::end(thesis::kCornerDenominator));
  const std::vector<DesignCorner> corners = {{"high", {{thesis::kHighCornerGain_m_per_V_s3}, denominator}},
                                             {"low", {{thesis::kLowCornerGain_m_per_V_s3}, denominator}}};
  ControllerDesignOptions options;
  options.reference_plant_gain = thesis::kReferencePlantGain;
  options.loop_gain_V_per_m = thesis::kReferenceLoopGain_V_per_m;
  options.integrator = true;  // exercises the integral path of the runtime
  const Expected<ControllerDesign> design = DesignController(corners, options);
  if (!design) return Fail(design.error().message);
  if (!design->summary.IsSolutionUsable()) return Fail(design->summary.message);
  nlohmann::ordered_json controller;
  controller["schema"] = SchemaName(kControllerKind, kControllerVersion);
  const nlohmann::ordered_json body = ControllerBody(*design);
  for (const auto& [key, value] : body.items()) controller[key] = value;
  if (!Write(dir + "/controller.json", controller)) return Fail("cannot write controller.json");

  // The arm (valvemap/arm/1 as sysid kinematics writes it, its fitted fields): the header's
  // vm_arm then compiles in every runtime build.
  const ArmGeometry arm = testing::TestArmGeometry();
  const nlohmann::ordered_json arm_document = {{"schema", SchemaName(kArmKind, kArmVersion)},
                                               {"l_bc_m", CombinedLinkLength<double>(arm)},
                                               {"l_ac_m", arm.l_ca_m},
                                               {"lvdt_zero_m", CylinderLengthFromAngle(arm, arm.theta_min_rad)},
                                               {"angle_offset_rad", std::atan(arm.l_bd_m / arm.l_dc_m)},
                                               {"range_rad", {arm.theta_min_rad, arm.theta_max_rad}},
                                               {"piston_area_m2", testing::kTestPistonArea_m2}};
  if (!Write(dir + "/arm.json", arm_document)) return Fail("cannot write arm.json");

  ExportOptions export_options;
  export_options.model_path = dir + "/model.json";
  export_options.zone_path = dir + "/zone.json";
  export_options.controller_path = dir + "/controller.json";
  export_options.prefix = argv[2];
  export_options.meter_out_model_path = dir + "/model_at.json";
  export_options.meter_out_bias_m = 0.1e-3;
  export_options.arm_path = dir + "/arm.json";
  // The online map update, with settings other than the defaults so that the check sees them pass.
  export_options.adaptation = MapAdaptationOptions{};
  export_options.adaptation->bound = 0.15;
  export_options.adaptation->forgetting = 0.999;
  export_options.adaptation->steady_window_s = 0.08;
  const Expected<ExportResult> result = ExportController(export_options);
  if (!result) return Fail(result.error().message);
  if (!WriteFileAtomically(dir + "/" + export_options.prefix + "_params.h", result->header) ||
      !WriteFileAtomically(dir + "/golden.txt", result->golden)) {
    return Fail("cannot write the header or the golden vectors");
  }
  return 0;
}

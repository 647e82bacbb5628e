// The whole machine in the header: an arm identified by the kinematics fit (sysid kinematics) on
// simulated recordings, exported as vm_arm (valvemap export --arm), read back from the header and
// run in the closed loop (valvesim lffc --header) with no rig for the controller side.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "base/json_document.h"
#include "export/c_header.h"
#include "export/export_artifacts.h"
#include "kinematics/arm_document.h"
#include "kinematics/arm_fit.h"
#include "kinematics/arm_fit_document.h"
#include "proof/header_reader.h"
#include "proof/lffc_run.h"
#include "proof/loop_parameters.h"
#include "proof/test/loop_fixture.h"
#include "sim/procedures.h"

namespace valvemap::proof {
namespace {

LffcCase Find(const std::string& name) {
  const std::vector<LffcCase> matrix = ThesisLffcMatrix();
  return *std::find_if(matrix.begin(), matrix.end(), [&](const LffcCase& c) { return c.name == name; });
}

// arm.json from the kinematics fit on one simulated minute of `rig` (valvesim kinematics).
std::string WriteIdentifiedArm(const testing::ScratchDir& dir, const sim::Rig& rig) {
  sim::SimulationSetup setup;
  setup.rig = rig;
  const sim::KinematicsOptions options;
  Expected<std::vector<sim::SimulatedRun>> runs = sim::SimulateKinematics(setup, options);
  EXPECT_TRUE(runs.has_value());
  const sim::SimulatedRun& run = runs->front();
  Expected<ArmFit> fit =
      FitArmKinematics({{run.name, 1.0 / options.sample_rate_Hz, run.Values("theta"), run.Values("cyl")}});
  EXPECT_TRUE(fit.has_value());
  nlohmann::ordered_json document;
  document["schema"] = SchemaName(kArmKind, kArmVersion);
  document.update(ArmFitBody(*fit, ArmFitOptions{}, {ArmFromRig(rig).piston_area_m2, std::nullopt, "metadata"}));
  return dir.Write("arm.json", *SerializeDocument(document));
}

struct Loops {
  sim::Rig plant = testing::ExactMapRig();
  vm_feedforward_controller documents_rig_arm{};  // documents mode, the rig's arm (no --arm)
  vm_feedforward_controller documents_arm{};      // documents mode with --arm
  vm_feedforward_controller header{};             // --header, the controller built with no rig
};

Loops MakeLoops() {
  Loops loops;
  const testing::ScratchDir dir("valvemap_header_arm_test");
  LoopDocuments documents =
      testing::WriteLoopDocuments(dir, testing::ExactMap(loops.plant), testing::ThesisCornerDesign(false));
  Expected<LoopInputs> rig_arm = ReadLoopParameters(documents);
  EXPECT_TRUE(rig_arm.has_value());
  loops.documents_rig_arm = MakeFeedforwardController(rig_arm->parameters, loops.plant);

  documents.arm_path = WriteIdentifiedArm(dir, loops.plant);
  Expected<LoopInputs> with_arm = ReadLoopParameters(documents);
  EXPECT_TRUE(with_arm.has_value());
  loops.documents_arm = MakeFeedforwardController(with_arm->parameters, loops.plant);

  ExportOptions export_options;
  export_options.model_path = documents.model_path;
  export_options.zone_path = documents.zone_path;
  export_options.controller_path = documents.controller_path;
  export_options.arm_path = documents.arm_path;
  Expected<ExportResult> exported = ExportController(export_options);
  EXPECT_TRUE(exported.has_value());
  LoopDocuments header;
  header.header_path = dir.Write("valve_params.h", exported->header);
  Expected<LoopInputs> from_header = ReadLoopParameters(header);
  EXPECT_TRUE(from_header.has_value());
  EXPECT_EQ(from_header->banner, "header     " + header.header_path + "\narm        the header's\n\n");
  // A rig whose arm and cylinder are nothing like the plant's: the controller must not use them.
  sim::Rig unrelated = sim::DefaultRig();
  unrelated.arm.geometry.l_ca_m *= 2.0;
  unrelated.cylinder.bore_m *= 2.0;
  loops.header = MakeFeedforwardController(from_header->parameters, unrelated);
  return loops;
}

const Loops& SharedLoops() {
  static const Loops loops = MakeLoops();
  return loops;
}

TEST(HeaderArm, TheHeaderCarriesTheArmDocumentsArmExactly) {
  const Loops& loops = SharedLoops();
  const vm_arm& a = loops.header.arm;
  const vm_arm& b = loops.documents_arm.arm;
  // %.17g round-trips a double exactly.
  EXPECT_EQ(a.l_bc_m, b.l_bc_m);
  EXPECT_EQ(a.l_ac_m, b.l_ac_m);
  EXPECT_EQ(a.theta_offset_rad, b.theta_offset_rad);
  EXPECT_EQ(a.theta_min_rad, b.theta_min_rad);
  EXPECT_EQ(a.theta_max_rad, b.theta_max_rad);
  EXPECT_EQ(a.piston_area_m2, b.piston_area_m2);
}

// The done-when of the whole-machine header: --header with no rig for the controller gives the
// documents mode's figures. With the same arm (the export's --arm) they are the same run, equal
// to the last bit; against the documents mode on the rig's own arm the identified kinematics
// (within 1 % in l_AB', kinematics/test/arm_fit_test.cc) move the mean %RSRE (1.6 % up,
// 2.7 % down) by measured 0.008 and 0.003 points; 0.3 points would catch a wrong piston area or
// kinematics (each a change of 10 % or more).
TEST(HeaderArm, LffcWithTheHeaderReproducesTheDocumentsMode) {
  constexpr double kIdentifiedArmShift_pct = 0.3;
  const Loops& loops = SharedLoops();
  for (const char* name : {"const+0.2_5.52MPa", "const-0.2_5.52MPa"}) {
    const LffcResult header = RunLffcCase(loops.plant, loops.header, Find(name), LffcOptions{}, 0);
    const LffcResult documents = RunLffcCase(loops.plant, loops.documents_arm, Find(name), LffcOptions{}, 0);
    const LffcResult rig_arm = RunLffcCase(loops.plant, loops.documents_rig_arm, Find(name), LffcOptions{}, 0);
    EXPECT_EQ(header.mean_rsre_pct, documents.mean_rsre_pct) << name;
    EXPECT_EQ(header.evaluated_periods, documents.evaluated_periods) << name;
    EXPECT_NEAR(header.mean_rsre_pct, rig_arm.mean_rsre_pct, kIdentifiedArmShift_pct) << name;
  }
}

}  // namespace
}  // namespace valvemap::proof

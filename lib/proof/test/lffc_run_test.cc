// The exported LFFC (vm_feedforward_step with the structs `valvemap export` writes) on a virtual
// rig whose flow law IS the exported map: the feedforward is exact, so what remains is the spool
// loop's and the arm's dynamics, the sensors and the lines: a tight bound on the velocity error.
#include "proof/lffc_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "proof/loop_parameters.h"
#include "proof/test/loop_fixture.h"
#include "tolerance.h"

namespace valvemap::proof {
namespace {

struct ExactLoop {
  sim::Rig rig = testing::ExactMapRig();
  vm_feedforward_controller controller{};
};

ExactLoop MakeExactLoop(bool integrator = false) {
  ExactLoop loop;
  const testing::ScratchDir dir("valvemap_lffc_run_test");
  Expected<LoopInputs> inputs = ReadLoopParameters(
      testing::WriteLoopDocuments(dir, testing::ExactMap(loop.rig), testing::ThesisCornerDesign(integrator)));
  EXPECT_TRUE(inputs.has_value()) << inputs.error().message;
  loop.controller = MakeFeedforwardController(inputs->parameters, loop.rig);
  return loop;
}

LffcCase Find(const std::string& name) {
  const std::vector<LffcCase> matrix = ThesisLffcMatrix();
  const auto found = std::find_if(matrix.begin(), matrix.end(), [&](const LffcCase& c) { return c.name == name; });
  EXPECT_NE(found, matrix.end()) << name;
  return *found;
}

// The thesis's matrix: 24 + 3 (+ 3 with eq 5.11) + 4 cases, the sinusoids carrying the thesis's figures.
TEST(LffcMatrix, ThesisCases) {
  const std::vector<LffcCase> matrix = ThesisLffcMatrix();
  ASSERT_EQ(matrix.size(), 34u);
  EXPECT_EQ(std::count_if(matrix.begin(), matrix.end(),
                          [](const LffcCase& c) { return c.group == LffcGroup::kConstantVelocity; }),
            24);
  EXPECT_EQ(*Find("sine0.2Hz_5.17MPa").thesis_pct, thesis::kSinusoidMeanRsre_pct[1]);
  EXPECT_FALSE(Find("const+0.1_4.14MPa").thesis_pct.has_value());
  EXPECT_FALSE(Find("sine0.2Hz_5.17MPa_eq5.11").thesis_pct.has_value());
}

// Constant 0.2 rad/s up and down at 5.52 MPa with the exact map. What is left with the thesis's
// type-0 MRC: the spool's steady state (98.8 % of the command, the reference model's DC gain)
// and its lag behind a command that changes along the stroke (the reference model's dominant
// pole -18.4 rad/s: 54 ms; the meter-out opening changes fastest, as the cap pressure follows
// the gravity load): measured 1.1 % up, 3.3 % down; and the RVDT noise through the 0.2 s slope,
// 1.1e-3 rad/s (0.4 % mean absolute at 0.2 rad/s). A 4 % bound leaves no room for a kinematics,
// metering or unit error (each would be tens of %).
TEST(LffcRun, ExactMapTracksConstantVelocity) {
  constexpr double kExactMapMeanRsre_pct = 4.0;
  const ExactLoop loop = MakeExactLoop(false);
  for (const char* name : {"const+0.2_5.52MPa", "const-0.2_5.52MPa"}) {
    const LffcResult r = RunLffcCase(loop.rig, loop.controller, Find(name), LffcOptions{}, 0);
    EXPECT_GT(r.evaluated_periods, 3000) << name;
    EXPECT_LE(r.mean_rsre_pct, kExactMapMeanRsre_pct) << name;
    EXPECT_TRUE(r.in_zone) << name << ": the zone covers the whole map";
  }
}

// With the integrator (thesis future work 1, `sysid design --integrator`) the spool reaches its
// command: only the noise (0.4 %) and the residual lag remain, measured 0.75 % up and 0.68 % down.
TEST(LffcRun, ExactMapWithIntegratorIsWithinTheNoise) {
  constexpr double kIntegratorMeanRsre_pct = 1.5;
  const ExactLoop loop = MakeExactLoop(true);
  for (const char* name : {"const+0.2_5.52MPa", "const-0.2_5.52MPa"}) {
    const LffcResult r = RunLffcCase(loop.rig, loop.controller, Find(name), LffcOptions{}, 0);
    EXPECT_LE(r.mean_rsre_pct, kIntegratorMeanRsre_pct) << name;
  }
}

// Preview on the exact map with the integrator: with no map error left, the reference model's
// lag (T_p = 60.3 ms) is what holds the sinusoids back. Commanding the flow for t + T_p removes
// it: measured 3.03 / 3.94 / 5.36 % at 0.1 / 0.2 / 0.3 Hz against 3.94 / 8.78 / 15.30 % without,
// drift under 0.6 deg and tip error under 1.4 cm (the thesis's < 1 deg and < 6 cm); the constant
// cases gain from the kinematics evaluated at the previewed angle (0.54 / 0.52 % against 0.75 /
// 0.68 %). Bounds: the thesis's drift and tip figures, 6 % mean (under its 8.40 % at 0.3 Hz), at
// most half the lagging figure at 0.2 and 0.3 Hz.
TEST(LffcRun, ExactMapPreviewRemovesTheReferenceModelLag) {
  constexpr double kPreviewSineMeanRsre_pct = 6.0;
  constexpr double kLagRemovedRatio = 0.5;
  const ExactLoop loop = MakeExactLoop(true);
  for (const char* name : {"sine0.1Hz_5.17MPa", "sine0.2Hz_5.17MPa", "sine0.3Hz_5.17MPa"}) {
    const LffcResult r = RunLffcCase(loop.rig, loop.controller, Find(name), LffcOptions{}, 0);
    ASSERT_TRUE(r.without_preview.has_value());
    EXPECT_TRUE(valvemap::testing::IsNearAbsolute(r.preview_s, 0.0603, 5e-4, "preview [s]"));
    EXPECT_LE(r.mean_rsre_pct, kPreviewSineMeanRsre_pct) << name;
    EXPECT_LE(std::abs(r.drift_rad), thesis::kSinusoidDrift_rad) << name;
    EXPECT_LT(r.tip_error_m, thesis::kSinusoidTipError_m) << name;
    if (std::string(name) != "sine0.1Hz_5.17MPa") {
      EXPECT_LE(r.mean_rsre_pct, kLagRemovedRatio * r.without_preview->mean_rsre_pct) << name;
    }
  }
  for (const char* name : {"const+0.2_5.52MPa", "const-0.2_5.52MPa"}) {
    const LffcResult r = RunLffcCase(loop.rig, loop.controller, Find(name), LffcOptions{}, 0);
    EXPECT_LT(r.mean_rsre_pct, r.without_preview->mean_rsre_pct) << name;
  }
  // --no-preview: the thesis's controller, no second run.
  LffcOptions off;
  off.preview = false;
  const LffcResult r = RunLffcCase(loop.rig, loop.controller, Find("sine0.2Hz_5.17MPa"), off, 0);
  EXPECT_EQ(r.preview_s, 0.0);
  EXPECT_FALSE(r.without_preview.has_value());
  // ... the very run the preview run reports as its without-preview figures (same noise stream).
  const LffcResult on = RunLffcCase(loop.rig, loop.controller, Find("sine0.2Hz_5.17MPa"), LffcOptions{}, 0);
  EXPECT_EQ(r.mean_rsre_pct, on.without_preview->mean_rsre_pct);
  EXPECT_EQ(r.drift_rad, on.without_preview->drift_rad);
}

}  // namespace
}  // namespace valvemap::proof

// The exported LFFC (vm_feedforward_step with the structs `valvemap export` writes) on a virtual
// rig whose flow law IS the exported map: the feedforward is exact, so what remains is the spool
// loop's and the arm's dynamics, the sensors and the lines: a tight bound on the velocity error.
#include "proof/lffc_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "design/controller_document.h"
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

// A rig whose edges are closed over x0 = 1.3 mm (the bundled maps' opening start, where the
// default valve's full edge opens) and sharp beyond, Q = Cd w (|x| - x0) sqrt(2 dP / rho), and
// the map of it in eq 3.8's form: K = Cd w sqrt(2 / rho) (1 - x0 / x) has no exact eq 3.8 form, so
// b(x) = C4 + C5 e^{C6 x} (m = 0) is its least-squares fit in relative flow error over 1.35..4 mm
// (C6 on a 50 /m grid, C4 and C5 linear): within 4.3 % of the rig's flow, zero at 1.293 mm.
constexpr double kOverlap_m = 1.3e-3;

sim::Rig OverlappedRig() {
  sim::Rig rig = testing::ExactMapRig();
  rig.metering_edge.overlap_m = kOverlap_m;
  return rig;
}

ModifiedOrifice OverlappedMap(const sim::Rig& rig) {
  ModifiedOrifice model = testing::ExactMap(rig);
  const double c = model.c[3];
  double best_error = 1e300;
  for (int k = 1; k < 400; ++k) {
    const double c6 = -50.0 * k;
    double a00 = 0, a01 = 0, a11 = 0, b0 = 0, b1 = 0;
    const auto target = [](double x) { return 1.0 - kOverlap_m / x; };
    const auto grid = [](int i) { return 1.35e-3 + 2.65e-3 * i / 200; };
    for (int i = 0; i <= 200; ++i) {
      const double x = grid(i), t = target(x), w = 1.0 / (t * t), e = std::exp(c6 * x);
      a00 += w, a01 += w * e, a11 += w * e * e, b0 += w * t, b1 += w * e * t;
    }
    const double det = a00 * a11 - a01 * a01;
    const double c4 = (b0 * a11 - a01 * b1) / det, c5 = (a00 * b1 - a01 * b0) / det;
    double error = 0;
    for (int i = 0; i <= 200; ++i) {
      const double x = grid(i);
      error = std::max(error, std::abs((c4 + c5 * std::exp(c6 * x)) / target(x) - 1.0));
    }
    if (error < best_error) {
      best_error = error;
      model.c = {0.0, 0.0, 0.0, c * c4, c * c5, c6};
    }
  }
  model.domain.x_min_m = 1.4e-3;
  return model;
}

// Deadzone compensation (thesis future work 4) on the overlapped rig, integrator design, preview
// on: the reversal lead comes from the slew rate the controller document carries (the rig's own
// primary gain law and main stage at 3.45 MPa, SpoolSlewRate_m_per_s: 7.4 mm/s) and the map's
// opening start. Without the lead each reversal starts the 2.6 mm crossing, through which this
// valve passes no flow at all, when the flow reverses; with it the crossing is centred on the
// reversal. Measured at 0.2 / 0.3 Hz: 6.42 / 11.49 % with the lead against 9.99 / 17.19 % without,
// drift 0.55 / 0.32 deg, tip error 2.6 / 2.1 cm. Bounds: at most 80 % of the figure without the
// lead, and the thesis's 1 deg and 6 cm.
TEST(LffcRun, ReversalLeadCentresTheCrossingOfTheOverlap) {
  constexpr double kLeadRatio = 0.8;
  const sim::Rig rig = OverlappedRig();
  ControllerDesign design = testing::ThesisCornerDesign(true);
  const nlohmann::ordered_json plant = {
      {"primary",
       {{"slope_per_V", rig.primary_stage.gain_slope_per_V},
        {"offset_Pa_per_V", rig.primary_stage.gain_offset_Pa_per_V}}},
      {"main", {{"pilot_area_m2", rig.main_stage.pilot_area_m2}, {"beta_Ns_per_m", rig.main_stage.damping_Ns_per_m}}},
      {"operating_range", {{"supply_min_Pa", 3.45e6}}}};
  Expected<std::optional<double>> slew = SpoolSlewRate_m_per_s(plant, "plant.json", rig.primary_stage.saturation_V);
  ASSERT_TRUE(slew.has_value() && slew->has_value());
  design.slew_rate_m_per_s = *slew;
  const testing::ScratchDir dir("valvemap_lffc_reversal_test");
  Expected<LoopInputs> inputs = ReadLoopParameters(testing::WriteLoopDocuments(dir, OverlappedMap(rig), design));
  ASSERT_TRUE(inputs.has_value()) << inputs.error().message;
  const vm_feedforward_controller controller = MakeFeedforwardController(inputs->parameters, rig);
  // Half the 2 x 1.293 mm crossing at the slew rate.
  EXPECT_TRUE(valvemap::testing::IsNearRelative(controller.reversal_lead_s, 1.293e-3 / **slew, 2e-3, "lead [s]"));
  LffcOptions no_lead;
  no_lead.reversal_lead = false;
  for (const char* name : {"sine0.2Hz_5.17MPa", "sine0.3Hz_5.17MPa"}) {
    const LffcResult with = RunLffcCase(rig, controller, Find(name), LffcOptions{}, 0);
    const LffcResult without = RunLffcCase(rig, controller, Find(name), no_lead, 0);
    EXPECT_EQ(with.reversal_lead_s, controller.reversal_lead_s);
    EXPECT_EQ(without.reversal_lead_s, 0.0);
    EXPECT_LE(with.mean_rsre_pct, kLeadRatio * without.mean_rsre_pct) << name;
    EXPECT_LE(std::abs(with.drift_rad), thesis::kSinusoidDrift_rad) << name;
    EXPECT_LT(with.tip_error_m, thesis::kSinusoidTipError_m) << name;
  }
}

}  // namespace
}  // namespace valvemap::proof

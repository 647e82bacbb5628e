// The constant-velocity matrix on a valve whose flow gain drifts -10 % over 60 s (lffc_drift.h),
// with the exported maps and with the online map update. The rig's law is the exported map
// (loop_fixture.h), so without drift the feedforward is exact and what the drift does is all
// there is to see: the fixed maps lose the flow the valve lost, the adapted ones win it back.
#include "proof/lffc_drift.h"

#include <gtest/gtest.h>

#include "proof/loop_parameters.h"
#include "proof/test/loop_fixture.h"

namespace valvemap::proof {
namespace {

// The exact map of the fixture with the terms it lacks (C1, C2, C5 = 0: nothing for the update
// to scale) given a flow a millionth of the map's, so the controller's map is still the law.
ModifiedOrifice ExactMapWithEveryTerm(const sim::Rig& rig) {
  ModifiedOrifice model = testing::ExactMap(rig);
  const double c4 = model.c[3];
  const double dp = model.domain.dp_max_Pa;
  model.c[0] = 1e-6 * c4 / dp;  // C1 x dP^1.5 against C4 x dP^0.5 at the largest drop
  model.c[1] = 1e-6 * c4 / dp;
  model.c[2] = -1.0;
  model.c[4] = 1e-6 * c4;
  model.c[5] = -1.0;
  return model;
}

TEST(LffcDrift, TheUpdateBringsTheInZoneCasesBackUnderTenPercent) {
  const sim::Rig rig = testing::ExactMapRig();
  const testing::ScratchDir dir("valvemap_lffc_drift_test");
  Expected<LoopInputs> inputs =
      ReadLoopParameters(testing::WriteLoopDocuments(dir, ExactMapWithEveryTerm(rig), testing::ThesisCornerDesign()));
  ASSERT_TRUE(inputs.has_value()) << inputs.error().message;
  const vm_feedforward_controller controller = MakeFeedforwardController(inputs->parameters, rig);
  const Expected<std::vector<LffcDriftCase>> cases =
      RunLffcDriftMatrix(rig, controller, ThesisLffcMatrix(), LffcOptions{}, LffcDriftOptions{});
  ASSERT_TRUE(cases.has_value()) << cases.error().message;
  ASSERT_EQ(cases->size(), 24u);
  const LffcDriftSummary s = SummariseDrift(*cases);
  EXPECT_GE(s.in_zone, 20);
  // The done-when of the online update: every in-zone case at or under the 10 % of Sec. 5.5.1.
  EXPECT_EQ(s.adapted_within, s.in_zone);
  EXPECT_LE(s.adapted_worst_pct, thesis::kInZoneRsreBound_pct);
  for (const LffcDriftCase& c : *cases) {
    if (c.flow_gain_start > 0.9) continue;
    // On the fully drifted valve the fixed maps' openings pass 10 % too little flow: the velocity
    // is about 10 % short (measured 11.4-12.4 %, the exact map's own 1-3 % on top), so at least
    // 7 %; the update leaves at most a third of that (measured 1.4-2.7 %).
    EXPECT_GE(c.fixed.mean_rsre_pct, 7.0) << c.spec.name;
    EXPECT_LE(c.adapted.mean_rsre_pct, c.fixed.mean_rsre_pct / 3.0) << c.spec.name;
    // Every update the case took moved C1, C2, C4, C5 together, to within 2 % of the true 0.9.
    const std::array<double, 4>& ratios = c.spec.velocity_rad_s > 0.0 ? c.ratios_in : c.ratios_out;
    for (const double r : ratios) EXPECT_NEAR(r, 0.9, 0.02) << c.spec.name;
  }
}

TEST(LffcDrift, OptionsOutOfRangeNameTheirFlag) {
  LffcDriftOptions o;
  o.drift.change = -1.0;
  EXPECT_EQ(o.Validate().error().message, "--drift-change: expected a fraction in (-1, 1)");
  o = LffcDriftOptions{};
  o.drift.ramp_s = 0.0;
  EXPECT_EQ(o.Validate().error().message, "--drift-ramp-s: expected a positive time");
  o = LffcDriftOptions{};
  o.adaptation.forgetting = 2.0;
  EXPECT_EQ(o.Validate().error().message, "--forgetting: expected a factor in (0, 1]");
}

}  // namespace
}  // namespace valvemap::proof

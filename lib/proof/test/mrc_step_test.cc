// The exported MRC (the runtime's vm_spool_controller with the structs `valvemap export` writes)
// in the loop on the thesis's corner plants (eqs 2.37-2.38) behaves as its design says, and on
// the virtual rig's valve meets the thesis's spool-step figures (Sec. 2.3).
#include "proof/mrc_step.h"

#include <gtest/gtest.h>

#include "design/step_response.h"
#include "proof/loop_parameters.h"
#include "proof/test/loop_fixture.h"
#include "proof/thesis_results.h"
#include "tolerance.h"

namespace valvemap::proof {
namespace {

using valvemap::testing::IsNearRelative;

// 0.1 mm: the loops are linear (scale-free) while unsaturated, and the low corner's spool loop
// saturates at +-3 V on a 1 mm step.
constexpr double kStep_m = 1e-4;
constexpr double kStepTime_s = 0.1;
constexpr double kDuration_s = 4.0;  // the low corner's whole controller settles in ~2 s

vm_spool_controller ExportedController(const ControllerDesign& design) {
  const testing::ScratchDir dir("valvemap_mrc_step_test");
  const sim::Rig rig = testing::ExactMapRig();
  Expected<LoopInputs> inputs = ReadLoopParameters(testing::WriteLoopDocuments(dir, testing::ExactMap(rig), design));
  EXPECT_TRUE(inputs.has_value()) << inputs.error().message;
  return *inputs->parameters.spool_controller;
}

// At each corner the closed loop (reference model, spool loop, plant) is the design's `overall`
// transfer function: the runtime's discrete loop must give its step. The loop's only departure is
// the one-period delay of a sampled controller (the measured spool is the previous period's):
// 1 ms against rise times of 0.1-1 s, so 2 % of the rise time holds it.
TEST(MrcStep, CornerPlantsFollowTheDesignedClosedLoop) {
  constexpr double kSampledLoop = 0.02;
  const ControllerDesign design = testing::ThesisCornerDesign();
  const vm_spool_controller controller = ExportedController(design);
  for (const CornerAnalysis& corner : design.corners) {
    const SpoolStepResult r = RunSpoolStep(controller, TransferFunctionPlant(corner.plant, controller.period_s),
                                           kStep_m, kStepTime_s, kDuration_s);
    EXPECT_EQ(r.saturated_periods, 0) << corner.name << ": a linear comparison needs an unsaturated loop";
    // The design's step, sampled like the loop, delayed to the step time.
    const std::vector<double> unit =
        StepResponse(corner.overall, controller.period_s, static_cast<int>(r.trace.t_s.size()));
    std::vector<double> expected(r.trace.t_s.size(), 0.0);
    const std::size_t offset = static_cast<std::size_t>(std::lround(kStepTime_s / controller.period_s));
    for (std::size_t k = offset; k < expected.size(); ++k) expected[k] = kStep_m * unit[k - offset];
    const StepMetrics truth = MeasureStep(r.trace.t_s, expected, kStepTime_s, 0.0, kStep_m);
    ASSERT_TRUE(truth.rose && r.spool.rose) << corner.name;
    EXPECT_TRUE(IsNearRelative(r.spool.rise_time_s, truth.rise_time_s, kSampledLoop, corner.name + " rise time [s]"));
    EXPECT_TRUE(IsNearRelative(r.spool.final_value, kStep_m * corner.steady_state_ratio, kSampledLoop,
                               corner.name + " final spool [m]"));
  }
}

// The high corner's loop is fast enough that the spool follows the reference model itself
// (thesis Figs. 2.31-2.33: the MRC makes the valve look like its reference model): rise time
// within 10 % of the model's (the spool loop's own lag adds its ~10 ms).
TEST(MrcStep, HighCornerTracksTheReferenceModel) {
  constexpr double kModelTracking = 0.10;
  const ControllerDesign design = testing::ThesisCornerDesign();
  const vm_spool_controller controller = ExportedController(design);
  const CornerAnalysis& high = design.corners.front();
  ASSERT_EQ(high.name, "high");
  const SpoolStepResult r = RunSpoolStep(controller, TransferFunctionPlant(high.plant, controller.period_s), kStep_m,
                                         kStepTime_s, kDuration_s);
  EXPECT_TRUE(IsNearRelative(r.spool.rise_time_s, r.reference.rise_time_s, kModelTracking, "rise time [s]"));
  // No overshoot: the final value (mean of the last 10 %) may sit 1e-10 % below the last samples.
  EXPECT_TRUE(valvemap::testing::IsNearAbsolute(r.spool.overshoot_pct, 0.0, 1e-6, "overshoot [%]"));
}

// The virtual rig's valve at 38 degC (K_T = 1, between the thesis's corners' gains) with the
// MRC designed on the thesis corners: the thesis's spool-step figures (thesis_results.h) —
// rise-time spread across 3.45..6.89 MPa below 0.1 s, no overshoot beyond the LVDT's noise
// (2 um on 1 mm: 0.5 % allowed), steady state within 2 % of the thesis's ~98 %.
TEST(MrcStep, VirtualValveMeetsTheThesisFigures) {
  constexpr double kNoiseOvershoot_pct = 0.5;
  constexpr double kSteadyState_pct = 2.0;
  const vm_spool_controller controller = ExportedController(testing::ThesisCornerDesign());
  MrcStepOptions options;
  options.steps_m = {thesis::kMrcStepSmall_m};
  Expected<MrcStepSummary> summary = RunMrcSteps(sim::DefaultRig(), controller, options);
  ASSERT_TRUE(summary.has_value());
  ASSERT_EQ(summary->cases.size(), 3u);
  EXPECT_LT(summary->rise_time_spread_s.front(), thesis::kMrcRiseTimeSpread_s);
  for (const MrcStepCase& c : summary->cases) {
    EXPECT_LE(c.result.spool.overshoot_pct, kNoiseOvershoot_pct) << c.name;
    EXPECT_NEAR(100.0 - c.result.spool.steady_state_error_pct, 100.0 * thesis::kMrcSteadyStateRatio, kSteadyState_pct)
        << c.name;
  }
}

}  // namespace
}  // namespace valvemap::proof

// The controller design on the thesis's corner plants (eqs 2.37-2.38) against the thesis's
// numbers (Sec. 2.3) and against closed-form responses.
#include "design/controller_design.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/number_text.h"
#include "design/controller_document.h"
#include "design/step_response.h"
#include "design/thesis_controller.h"
#include "runtime/spool_controller.h"
#include "stage/thesis_parameters.h"
#include "tolerance.h"

namespace valvemap::testing {
namespace {

// The controller-export acceptance: the thesis's table to 1 %.
constexpr double kThesisTolerance = 0.01;
// The controller-export acceptance: discretised step response equal to the continuous one at the sample instants.
constexpr double kDiscretisationTolerance = 1e-6;

std::vector<DesignCorner> ThesisCorners() {
  const std::vector<double> denominator(std::begin(thesis::kCornerDenominator), std::end(thesis::kCornerDenominator));
  return {{"high", {{thesis::kHighCornerGain_m_per_V_s3}, denominator}},
          {"low", {{thesis::kLowCornerGain_m_per_V_s3}, denominator}}};
}

ControllerDesignOptions ThesisOptions() {
  ControllerDesignOptions options;
  options.reference_plant_gain = thesis::kReferencePlantGain;
  options.loop_gain_V_per_m = thesis::kReferenceLoopGain_V_per_m;
  options.period_s = thesis::kControlPeriod_s;
  return options;
}

TEST(ControllerDesignTest, ReproducesTheThesisReferenceModel) {
  const Expected<ControllerDesign> design = DesignController(ThesisCorners(), ThesisOptions());
  ASSERT_TRUE(design) << design.error().message;
  // Sec. 2.3: dominant pole -18.4 rad/s, settling time 0.218 s; digest: poles -83562, -181.8.
  ASSERT_EQ(design->reference_loop_poles.size(), 3u);
  EXPECT_TRUE(IsNearRelative(design->reference_loop_poles[0].real(), thesis::kReferenceDominantPole_rad_s,
                             kThesisTolerance, "dominant pole [rad/s]"));
  EXPECT_TRUE(IsNearRelative(design->reference_loop_poles[1].real(), -181.8, kThesisTolerance, "second pole [rad/s]"));
  EXPECT_TRUE(IsNearRelative(design->dropped_pole.real(), -83562, kThesisTolerance, "dropped pole [rad/s]"));
  EXPECT_TRUE(IsNearRelative(design->reference_loop_settling_time_s, thesis::kReferenceSettlingTime_s, kThesisTolerance,
                             "settling time [s]"));
  // eq 2.39 and the digest: s^2 + 200.2 s + 3344 (thesis 200.36, 3341.52), DC gain 0.988 of the
  // full loop, numerator ~3303 (the printed 3003 is G_low's gain).
  const TransferFunction& g = design->reference_model;
  ASSERT_EQ(g.denominator.size(), 3u);
  EXPECT_EQ(g.denominator[0], 1.0);
  EXPECT_TRUE(IsNearRelative(g.denominator[1], thesis::kReducedDenominatorPrinted[1], kThesisTolerance, "a1 [1/s]"));
  EXPECT_TRUE(IsNearRelative(g.denominator[2], thesis::kReducedDenominatorPrinted[2], kThesisTolerance, "a0 [1/s^2]"));
  EXPECT_TRUE(IsNearRelative(g.DcGain(), 6e7 / 6.0744e7, 1e-9, "DC gain"));
  EXPECT_TRUE(IsNearRelative(g.numerator[0], 3303.0, kThesisTolerance, "numerator [1/s^2]"));
  EXPECT_FALSE(IsNearRelative(g.numerator[0], thesis::kReducedNumeratorPrinted, kThesisTolerance));
}

TEST(ControllerDesignTest, AutomaticLoopGainPlacesThePole) {
  ControllerDesignOptions options = ThesisOptions();
  options.loop_gain_V_per_m.reset();
  options.pole_rad_s = thesis::kReferenceDominantPole_rad_s;
  const Expected<ControllerDesign> design = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(design) << design.error().message;
  // P = -D(-18.4) / 6000 = 10002 V/m: the thesis's 10000 to 1 %.
  EXPECT_TRUE(IsNearRelative(design->loop_gain_V_per_m, thesis::kReferenceLoopGain_V_per_m, kThesisTolerance,
                             "loop gain [V/m]"));
  EXPECT_TRUE(IsNearRelative(design->reference_loop_poles[0].real(), options.pole_rad_s, 1e-9, "pole [rad/s]"));
  // Without --reference-plant-gain: the geometric mean of the corner gains.
  options.reference_plant_gain.reset();
  const Expected<ControllerDesign> mid = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(mid);
  EXPECT_TRUE(IsNearRelative(mid->reference_plant_gain,
                             std::sqrt(thesis::kHighCornerGain_m_per_V_s3 * thesis::kLowCornerGain_m_per_V_s3), 1e-12,
                             "reference plant gain"));
}

// Closed form: n0 / ((s - p1)(s - p2)) has the step response
// K (1 + (p2 e^{p1 t} - p1 e^{p2 t}) / (p1 - p2)), K = n0 / (p1 p2).
TEST(ControllerDesignTest, DiscreteModelMatchesContinuousStepAtSamples) {
  const Expected<ControllerDesign> design = DesignController(ThesisCorners(), ThesisOptions());
  ASSERT_TRUE(design);
  const double p1 = design->reference_model_poles[0].real();
  const double p2 = design->reference_model_poles[1].real();
  const double k = design->reference_model.numerator[0] / (p1 * p2);
  const auto continuous = [&](double t) {
    return k * (1.0 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2));
  };
  // Through the runtime controller: its reference output x_ref(k) for a 1 mm step command.
  vm_spool_controller params{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) params.a[i][j] = design->discrete.phi(i, j);
    params.b[i] = design->discrete.gamma_late(i);
    params.c[i] = design->discrete.c(i);
  }
  params.period_s = thesis::kControlPeriod_s;
  params.voltage_min_V = -3;
  params.voltage_max_V = 3;
  params.command_limit_m = 4e-3;
  vm_spool_controller_state state{};
  constexpr double kStep_m = 1e-3;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    vm_real voltage = 0, reference = 0;
    vm_spool_controller_step(&params, &state, kStep_m, 0, &voltage, &reference);
    const double truth = kStep_m * continuous(n * thesis::kControlPeriod_s);
    worst = std::max(worst, std::abs(reference - truth) / kStep_m);
  }
  EXPECT_LE(worst, kDiscretisationTolerance) << "worst |x_ref - x_ref(t_k)| per unit step";
  EXPECT_GT(worst, 0.0);
}

TEST(ControllerDesignTest, CornersAndSpoolLoop) {
  const Expected<ControllerDesign> design = DesignController(ThesisCorners(), ThesisOptions());
  ASSERT_TRUE(design);
  ASSERT_EQ(design->corners.size(), 2u);
  // The automatic spool gain is the largest with real poles at every corner: the high corner's
  // two slow poles meet there, so 1 % more gain makes them complex.
  ControllerDesignOptions options = ThesisOptions();
  options.spool_gain_V_per_m = 1.01 * design->spool_gain_V_per_m;
  const Expected<ControllerDesign> faster = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(faster);
  EXPECT_GT(std::abs(faster->corners[0].spool_loop_poles[0].imag()), 0.0);
  EXPECT_EQ(design->corners[0].spool_loop_poles[0].imag(), 0.0);
  for (const CornerAnalysis& corner : design->corners) {
    // Type-0 spool loop: spool / command at rest = DC(ref) K P / (D(0) + K P).
    const double kp = corner.plant.numerator[0] * design->spool_gain_V_per_m;
    EXPECT_TRUE(IsNearRelative(corner.steady_state_ratio,
                               design->reference_model.DcGain() * kp / (thesis::kCornerDenominator[3] + kp), 1e-9,
                               corner.name + " steady state"));
    EXPECT_LE(corner.dominant_pole_rad_s, -1.0);
    EXPECT_GT(corner.settling_time_s, design->reference_model_settling_time_s * 0.99);
  }
  // With the integrator: unit DC gain of the reference model and of every corner.
  options = ThesisOptions();
  options.integrator = true;
  const Expected<ControllerDesign> integral = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(integral);
  EXPECT_TRUE(IsNearRelative(integral->reference_model.DcGain(), 1.0, 1e-12, "reference DC gain"));
  for (const CornerAnalysis& corner : integral->corners) {
    EXPECT_TRUE(IsNearRelative(corner.steady_state_ratio, 1.0, 1e-12, corner.name + " steady state"));
  }
}

// The outcome as the shared summary: the thesis design is complete; a reference-loop gain past
// the Routh limit of the cubic a3 s^3 + a2 s^2 + a1 s + (a0 + P K) (stable only while
// a2 a1 > a3 (a0 + P K): P < (a2 a1 / a3 - a0) / K ~ 5.08e7 V/m for the thesis's corners and
// K = 6000) is a numerically impossible design, returned for inspection, not an error.
TEST(ControllerDesignTest, SummarySaysWhetherTheDesignCanBeRight) {
  const Expected<ControllerDesign> thesis = DesignController(ThesisCorners(), ThesisOptions());
  ASSERT_TRUE(thesis.has_value()) << thesis.error().message;
  EXPECT_TRUE(thesis->summary.IsSolutionUsable());
  EXPECT_EQ(thesis->summary.BriefReport(), "converged");

  const double* d = thesis::kCornerDenominator;
  const double routh_limit_V_per_m = (d[1] * d[2] / d[0] - d[3]) / thesis::kReferencePlantGain;
  ControllerDesignOptions options = ThesisOptions();
  options.loop_gain_V_per_m = 0.99 * routh_limit_V_per_m;
  const Expected<ControllerDesign> stable = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(stable.has_value()) << stable.error().message;
  EXPECT_TRUE(stable->summary.IsSolutionUsable()) << stable->summary.BriefReport();
  EXPECT_TRUE(std::all_of(stable->reference_loop_poles.begin(), stable->reference_loop_poles.end(),
                          [](const auto& p) { return p.real() < 0.0; }));

  options.loop_gain_V_per_m = 2.0 * routh_limit_V_per_m;  // 1.01562e+08 V/m
  const Expected<ControllerDesign> unstable = DesignController(ThesisCorners(), options);
  ASSERT_TRUE(unstable.has_value()) << unstable.error().message;
  EXPECT_EQ(unstable->summary.termination, Termination::kNumericallyImpossible);
  EXPECT_FALSE(unstable->summary.IsSolutionUsable());
  EXPECT_EQ(unstable->summary.BriefReport(), "numerically impossible: the reference loop with P = " +
                                                 SixDigits(2.0 * routh_limit_V_per_m) + " V/m is unstable");
  // The design as far as it got: the loop's poles, a complex pair in the right half plane.
  ASSERT_EQ(unstable->reference_loop_poles.size(), 3u);
  EXPECT_GT(unstable->reference_loop_poles.front().real(), 0.0);
  EXPECT_TRUE(unstable->corners.empty());
}

TEST(ControllerDesignTest, BadOptions) {
  ControllerDesignOptions options = ThesisOptions();
  options.pole_rad_s = 5;
  Expected<ControllerDesign> design = DesignController(ThesisCorners(), options);
  ASSERT_FALSE(design);
  EXPECT_EQ(design.error().message, "--pole: expected a negative pole in rad/s, got 5");
  options = ThesisOptions();
  options.loop_gain_V_per_m = -1;
  design = DesignController(ThesisCorners(), options);
  ASSERT_FALSE(design);
  EXPECT_EQ(design.error().message, "--loop-gain: expected a positive gain, got -1");
  design = DesignController({}, ThesisOptions());
  ASSERT_FALSE(design);
  EXPECT_EQ(design.error().message, "expected at least one corner plant, got none");
}

// The spool's slew rate from the plant document's stage models: V_max (a Ps_min + b) A_p / beta*
// (docs/closed-loop.md's ~8 mm/s at 5.17 MPa for the default valve), carried by the controller document.
TEST(ControllerDocumentTest, SlewRateFromThePlantAndBackFromTheDocument) {
  const nlohmann::ordered_json plant = {{"primary", {{"slope_per_V", 0.0157}, {"offset_Pa_per_V", 122000.0}}},
                                        {"main", {{"pilot_area_m2", 2.54e-4}, {"beta_Ns_per_m", 18165.0}}},
                                        {"operating_range", {{"supply_min_Pa", 3.45e6}}}};
  Expected<std::optional<double>> slew = SpoolSlewRate_m_per_s(plant, "plant.json", 3.0);
  ASSERT_TRUE(slew.has_value() && slew->has_value());
  EXPECT_TRUE(IsNearRelative(**slew, 3.0 * (0.0157 * 3.45e6 + 122000.0) * 2.54e-4 / 18165.0, 1e-15, "slew [m/s]"));
  // Corner plants alone (no stage models): none.
  Expected<std::optional<double>> none =
      SpoolSlewRate_m_per_s({{"corners", nlohmann::ordered_json::array()}}, "plant.json", 3.0);
  ASSERT_TRUE(none.has_value());
  EXPECT_FALSE(none->has_value());
  nlohmann::ordered_json stalled = plant;
  stalled["primary"]["offset_Pa_per_V"] = -1e6;
  Expected<std::optional<double>> bad = SpoolSlewRate_m_per_s(stalled, "plant.json", 3.0);
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().message,
            "plant.json: primary, main: expected a positive spool speed at the voltage limit (K_p(Ps) A_p / beta*)");
  // Into the controller document and back.
  Expected<ControllerDesign> design = DesignController(ThesisCorners(), ThesisOptions());
  ASSERT_TRUE(design.has_value());
  design->slew_rate_m_per_s = **slew;
  nlohmann::ordered_json document = ControllerBody(*design);
  Expected<ControllerParameters> read = ControllerParametersFromDocument(document, "controller.json");
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_TRUE(read->slew_rate_m_per_s.has_value());
  EXPECT_EQ(*read->slew_rate_m_per_s, **slew);
  document["spool_loop"]["slew_rate_m_per_s"] = 0.0;
  read = ControllerParametersFromDocument(document, "controller.json");
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message, "controller.json: spool_loop/slew_rate_m_per_s: expected a positive speed");
  document["spool_loop"].erase("slew_rate_m_per_s");
  read = ControllerParametersFromDocument(document, "controller.json");
  ASSERT_TRUE(read.has_value());
  EXPECT_FALSE(read->slew_rate_m_per_s.has_value());
}

}  // namespace
}  // namespace valvemap::testing

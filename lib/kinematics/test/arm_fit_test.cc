// The kinematics fit on simulated arm recordings of known geometry (lib/sim: the pins' positions,
// not eq 4.11) and on noise-free eq 4.11 data where the geometry makes l_BC and l_AC inseparable.
#include "kinematics/arm_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kinematics/arm_kinematics.h"
#include "sim/cylinder_arm.h"
#include "sim/procedures.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kDeg = std::numbers::pi / 180.0;
// The acceptance of the kinematics identification: the velocity predicted from the angular
// velocity, and each length the data determine, within 1 % of the truth.
constexpr double kKinematicsTolerance = 0.01;
// The angle offset's determined threshold (1 % of its 1 rad scale) bounds its error the same way.
constexpr double kOffsetTolerance_rad = 0.01;

ArmRecording FromRun(const sim::SimulatedRun& run, double rate_Hz) {
  return ArmRecording{run.name, 1.0 / rate_Hz, run.Values("theta"), run.Values("cyl")};
}

struct Truth {
  double l_bc_m, l_ac_m, lvdt_zero_m, offset_rad;
};
Truth TruthOf(const ArmGeometry& g) {
  return {CombinedLinkLength<double>(g), g.l_ca_m, sim::PinDistance(g, g.theta_min_rad),
          std::atan(g.l_bd_m / g.l_dc_m)};
}

ArmFit FitSimulated(double sample_rate_Hz) {
  sim::KinematicsOptions options;
  options.sample_rate_Hz = sample_rate_Hz;
  Expected<std::vector<sim::SimulatedRun>> runs = sim::SimulateKinematics(sim::SimulationSetup{}, options);
  EXPECT_TRUE(runs.has_value());
  Expected<ArmFit> fitted = FitArmKinematics({FromRun(runs->front(), options.sample_rate_Hz)});
  EXPECT_TRUE(fitted.has_value());
  return *fitted;
}

// One 60 s record of the default rig (the thesis's 47 deg range), RVDT 0.05 deg, LVDT 10 um,
// sampled at 100 Hz (valvesim kinematics' default).
const ArmFit& DefaultRigFit() {
  static const ArmFit fit = FitSimulated(100.0);
  return fit;
}

// The same minute sampled at 1 kHz: ten times the samples, intervals sqrt(10) narrower.
const ArmFit& DenseFit() {
  static const ArmFit fit = FitSimulated(1000.0);
  return fit;
}

void ExpectDeterminedWithinTolerance(const ArmFit& fit) {
  const Truth truth = TruthOf(sim::DefaultRig().arm.geometry);
  const std::array<double, 4> expected = {truth.l_bc_m, truth.l_ac_m, truth.lvdt_zero_m, truth.offset_rad};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!fit.parameters[i].determined) continue;
    EXPECT_TRUE(IsNearRelative(fit.parameters[i].value, expected[i], kKinematicsTolerance, fit.parameters[i].label));
  }
  if (fit.parameters[kAngleOffset].determined) {
    EXPECT_TRUE(IsNearAbsolute(fit.parameters[kAngleOffset].value, truth.offset_rad, kOffsetTolerance_rad, "offset"));
  }
  for (const ArmParameterEstimate& e : fit.parameters) {
    EXPECT_EQ(e.standard_error.has_value(), e.determined) << e.label;
  }
}

TEST(ArmFit, RecordingCoversTheRangeOfMotion) {
  const ArmGeometry g = sim::DefaultRig().arm.geometry;
  const ArmFit& fit = DefaultRigFit();
  // The operator turns 0.5 deg inside each end (KinematicsOptions::turn_margin_rad); the arm
  // coasts a little further and the RVDT noise adds +-0.15 deg (3 sigma).
  constexpr double kTurnSlack_rad = 1.0 * kDeg;
  EXPECT_TRUE(IsNearAbsolute(fit.recorded_min_rad, g.theta_min_rad, kTurnSlack_rad, "lowest angle"));
  EXPECT_TRUE(IsNearAbsolute(fit.recorded_max_rad, g.theta_max_rad, kTurnSlack_rad, "highest angle"));
}

TEST(ArmFit, PredictsTheActuatorVelocityWithinOnePercentOverTheRange) {
  const ArmGeometry g = sim::DefaultRig().arm.geometry;
  const ArmFit& fit = DefaultRigFit();
  ASSERT_TRUE(fit.summary.IsSolutionUsable()) << fit.summary.BriefReport();
  const auto& p = fit.parameters;
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad; theta += 0.25 * kDeg) {
    constexpr double kRate_rad_per_s = 0.2;
    const double predicted =
        CylinderVelocity(p[kLbc].value, p[kLac].value, theta - p[kAngleOffset].value, kRate_rad_per_s);
    EXPECT_TRUE(IsNearRelative(predicted, CylinderVelocityFromAngularVelocity(g, theta, kRate_rad_per_s),
                               kKinematicsTolerance, "l_AB' at theta " + std::to_string(theta / kDeg) + " deg"));
  }
  // On the recorded signals the differentiated RVDT's noise (0.05 deg through the slope) is what
  // is left: Fig. 4.6's "very good agreement".
  constexpr double kMinVelocityFit_pct = 90.0;
  EXPECT_GT(fit.velocity.fit_pct, kMinVelocityFit_pct);
}

TEST(ArmFit, OverTheRangeTheLengthsArePoorlyDeterminedAndNamed) {
  const ArmFit& fit = DefaultRigFit();
  ASSERT_TRUE(fit.identifiability.identifiable);
  ExpectDeterminedWithinTolerance(fit);
  // Over 47 deg with one minute of 0.05 deg RVDT noise at 100 Hz, the lengths move together
  // along the weakest direction: their 95 % intervals are wider than 1 %; the offset is not.
  EXPECT_EQ(fit.Undetermined(), "l_BC, l_AC, LVDT zero");
  EXPECT_EQ(fit.weakest_combination, "+0.76 l_AC +0.46 LVDT zero -0.42 l_BC -0.19 angle offset theta - theta*");
}

TEST(ArmFit, DenserSamplingDeterminesEveryParameterWithinOnePercent) {
  const ArmFit& fit = DenseFit();
  ASSERT_TRUE(fit.summary.IsSolutionUsable()) << fit.summary.BriefReport();
  EXPECT_EQ(fit.Undetermined(), "");
  ExpectDeterminedWithinTolerance(fit);
}

// Equal links: l_AB depends on l_BC and l_AC through their sum alone to first order, so the
// shared check finds the direction l_BC - l_AC undetermined, and no parameter gets an error.
TEST(ArmFit, EqualLinksLeaveTheirDifferenceUndetermined) {
  constexpr double kLink_m = 0.32, kOffset_rad = 0.15, kZero_m = 0.3;
  ArmRecording r{"equal.csv", 0.01, {}, {}};
  for (double theta = -18.5 * kDeg; theta <= 28.75 * kDeg; theta += 0.05 * kDeg) {
    r.theta_rad.push_back(theta);
    r.cylinder_m.push_back(CylinderLength(kLink_m, kLink_m, theta - kOffset_rad) - kZero_m);
  }
  Expected<ArmFit> fit = FitArmKinematics({r});
  ASSERT_TRUE(fit.has_value());
  EXPECT_FALSE(fit->identifiability.identifiable);
  EXPECT_EQ(fit->identifiability.unidentifiable, "-0.71 l_bc_m +0.71 l_ac_m");
  EXPECT_FALSE(fit->uncertainty.has_value());
  EXPECT_EQ(fit->Undetermined(), "l_BC, l_AC, LVDT zero, angle offset theta - theta*");
}

// The fit's outcome as the shared summary (base/summary.h): Ceres' own words and counts.
TEST(ArmFit, SummaryOfTheConvergedAndOfAnIterationLimitedFit) {
  EXPECT_TRUE(DefaultRigFit().summary.IsSolutionUsable());
  // Pinned as Ceres 2.1 words it; the costs to two digits (the start's and the solution's).
  EXPECT_EQ(DefaultRigFit().summary.BriefReport(),
            "converged after 54 iterations, cost 1.2e+02 -> 2.3e-03: Function tolerance reached. "
            "|cost_change|/cost: 3.810436e-16 <= 1.000000e-14");
  sim::KinematicsOptions procedure;
  Expected<std::vector<sim::SimulatedRun>> runs = sim::SimulateKinematics(sim::SimulationSetup{}, procedure);
  ASSERT_TRUE(runs.has_value());
  ArmFitOptions one_iteration;
  one_iteration.max_iterations = 1;
  const Expected<ArmFit> limited = FitArmKinematics({FromRun(runs->front(), procedure.sample_rate_Hz)}, one_iteration);
  ASSERT_TRUE(limited.has_value()) << limited.error().message;
  EXPECT_EQ(limited->summary.termination, Termination::kNoConvergence);
  EXPECT_FALSE(limited->summary.IsSolutionUsable());
  EXPECT_EQ(limited->summary.BriefReport(),
            "not converged after 1 iteration, cost 5.5e+00 -> 2.8e-02: Maximum number of iterations reached. "
            "Number of iterations: 1.");
  one_iteration.max_iterations = 0;
  const Expected<ArmFit> refused = FitArmKinematics({FromRun(runs->front(), procedure.sample_rate_Hz)}, one_iteration);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().message, "max_iterations: expected at least 1 iteration");
}

TEST(ArmFit, FlatRecordingIsBadInput) {
  ArmRecording r{"still.csv", 0.01, std::vector<double>(50, 0.1), std::vector<double>(50, 0.02)};
  Expected<ArmFit> fit = FitArmKinematics({r});
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().message, "still.csv: the arm angle spans less than 1 deg: nothing to fit eq 4.11 to");
}

}  // namespace
}  // namespace valvemap

#include "sim/spool_flow_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/flow_gain_drift.h"
#include "tolerance.h"

namespace valvemap::sim {
namespace {

using testing::IsNearRelative;

constexpr double kMm = 1e-3;
constexpr double kMPa = 1e6;

class SpoolFlowLawTest : public ::testing::Test {
 protected:
  Rig rig_ = DefaultRig();
  SpoolFlowLaw law_{rig_.metering_edge, rig_.fluid};
};

// Physical invariants of any flow model (STYLE.md): zero at zero dp, rising with opening and
// with dp, odd in dp.
TEST_F(SpoolFlowLawTest, PhysicalInvariants) {
  for (double x = 0.0; x <= 4.0 * kMm; x += 0.1 * kMm) {
    EXPECT_EQ(law_.MeterInFlow(x, 0.0), 0.0);
    for (double dp = 0.1 * kMPa; dp <= 7.0 * kMPa; dp += 0.3 * kMPa) {
      const double q = law_.MeterInFlow(x, dp);
      EXPECT_GT(q, 0.0);
      EXPECT_GT(law_.MeterInFlow(x + 0.05 * kMm, dp), q);
      EXPECT_GT(law_.MeterInFlow(x, dp + 0.1 * kMPa), q);
      EXPECT_EQ(law_.Edge(x, -dp).q_m3_per_s, -law_.Edge(x, dp).q_m3_per_s);
    }
  }
}

// Fully open, high dp: the discharge coefficient has reached Cd_inf and the law is the
// classical turbulent orifice (eq 3.2) on the notch and full-edge areas.
// The flow-gain factor scales the orifice flows and leaves the leakage (the covered edge's
// flow at null) alone; the drift ramps it linearly and holds it.
TEST_F(SpoolFlowLawTest, FlowGainScalesTheOrificesNotTheLeakage) {
  constexpr double kRoundOff = 1e-14;
  constexpr double kDp = 5.0 * kMPa;
  const double closed = law_.MeterInFlow(0.0, kDp);
  const double open = law_.MeterInFlow(2.0 * kMm, kDp);
  SpoolFlowLaw drifted = law_;
  drifted.SetFlowGain(0.9);
  EXPECT_EQ(drifted.MeterInFlow(0.0, kDp), closed);
  // Open, Q(g) = g Q_orifice + Q_leak with the leakage through the shortest seal (laminar annulus).
  const MeteringEdgeParameters& e = rig_.metering_edge;
  const double mu = rig_.fluid.density_kg_per_m3 * rig_.fluid.viscosity_m2_per_s;
  const double leakage = std::numbers::pi * e.spool_diameter_m * std::pow(e.radial_clearance_m, 3) * kDp /
                         (12.0 * mu * e.min_seal_length_m);
  EXPECT_TRUE(IsNearRelative(drifted.MeterInFlow(2.0 * kMm, kDp), 0.9 * (open - leakage) + leakage, kRoundOff,
                             "drifted flow [m^3/s]"));
  const FlowGainDrift drift{-0.1, 60.0};
  EXPECT_EQ(drift.Factor(-1.0), 1.0);
  EXPECT_TRUE(IsNearRelative(drift.Factor(30.0), 0.95, kRoundOff, "half way"));
  EXPECT_TRUE(IsNearRelative(drift.Factor(120.0), 0.9, kRoundOff, "held"));
  EXPECT_EQ(FlowGainDrift{}.Factor(30.0), 1.0);
}

TEST_F(SpoolFlowLawTest, TurbulentLimitIsEq32) {
  const MeteringEdgeParameters& e = rig_.metering_edge;
  const double x = 4.0 * kMm, dp = 7.0 * kMPa;
  const double area =
      e.notch_area_gradient_m * (e.notch_end_m - e.overlap_m) + e.full_area_gradient_m * (x - e.notch_end_m);
  const double turbulent = e.discharge_coefficient * area * std::sqrt(2.0 * dp / rig_.fluid.density_kg_per_m3);
  // Plus the clearance leakage along the shortest seal (laminar annulus, the law's third path).
  const double mu = rig_.fluid.density_kg_per_m3 * rig_.fluid.viscosity_m2_per_s;  // at T_ref
  const double c = e.radial_clearance_m;
  const double leakage = std::numbers::pi * e.spool_diameter_m * c * c * c / (12.0 * mu * e.min_seal_length_m) * dp;
  // tanh(2 lambda / lambda_crit) with lambda > 8e3 on both orifices here: 1 - tanh < 1e-12.
  constexpr double kTurbulentLimit = 1e-9;
  EXPECT_TRUE(IsNearRelative(law_.MeterInFlow(x, dp), turbulent + leakage, kTurbulentLimit, "Q [m^3/s]"));
}

// Tiny dp: laminar, Q proportional to dp (eq 3.3 form).
TEST_F(SpoolFlowLawTest, LaminarLimitIsLinearInDp) {
  const double x = 2.0 * kMm, dp = 1.0;       // 1 Pa: lambda ~ 5, deep in the laminar range
  constexpr double kLaminarLinearity = 1e-3;  // tanh(u) = u (1 - u^2 / 3): u ~ 0.01 here
  EXPECT_TRUE(
      IsNearRelative(law_.MeterInFlow(x, 2.0 * dp), 2.0 * law_.MeterInFlow(x, dp), kLaminarLinearity, "Q(2 dp)"));
}

// Thesis Sec. 3.2.3: the flow changes abruptly between 1.2 and 1.4 mm.
TEST_F(SpoolFlowLawTest, AbruptChangeBetween12And14Mm) {
  const double dp = 3.5 * kMPa;
  const double below = law_.MeterInFlow(1.2 * kMm, dp) - law_.MeterInFlow(1.0 * kMm, dp);
  const double across = law_.MeterInFlow(1.4 * kMm, dp) - law_.MeterInFlow(1.2 * kMm, dp);
  EXPECT_GT(across, 3.0 * below);
  // Leakage at null: closed edge, flow through the clearance only, small but not zero.
  const double leak = law_.MeterInFlow(0.0, 5.0 * kMPa);
  EXPECT_GT(leak, 0.0);
  EXPECT_LT(leak, 1e-2 * law_.MeterInFlow(1.4 * kMm, 5.0 * kMPa));
}

// The analytic derivative the node solver uses, against central differences.
TEST_F(SpoolFlowLawTest, DerivativeMatchesFiniteDifferences) {
  constexpr double kDifference = 1e-5;  // relative; h = 1e-4 dp
  for (const double x : {0.1 * kMm, 0.8 * kMm, 1.35 * kMm, 3.0 * kMm}) {
    for (const double dp : {1e3, 1e5, 2e6}) {
      const double h = 1e-4 * dp;
      const double numeric = (law_.Edge(x, dp + h).q_m3_per_s - law_.Edge(x, dp - h).q_m3_per_s) / (2.0 * h);
      EXPECT_TRUE(IsNearRelative(law_.Edge(x, dp).dq_ddp_m3_per_s_Pa, numeric, kDifference, "dQ/ddp"));
    }
  }
}

// Warmer oil is thinner: the discharge coefficient (Reynolds number) rises at low flow.
TEST_F(SpoolFlowLawTest, ThinnerOilPassesMoreFlowAtSmallOpenings) {
  SpoolFlowLaw cold(rig_.metering_edge, rig_.fluid), warm(rig_.metering_edge, rig_.fluid);
  cold.SetTemperature(20.0);
  warm.SetTemperature(50.0);
  EXPECT_GT(warm.MeterInFlow(0.5 * kMm, 0.5 * kMPa), cold.MeterInFlow(0.5 * kMm, 0.5 * kMPa));
}

}  // namespace
}  // namespace valvemap::sim

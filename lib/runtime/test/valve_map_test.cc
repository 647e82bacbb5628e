// The runtime's valve map (eq 3.8) and inverse (eq 5.4) against the C++ model of truth
// (lib/orifice/modified_orifice.h), for whichever vm_real this build uses.
#include "runtime/valve_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "design/thesis_controller.h"
#include "runtime/first_order_inverse.h"
#include "runtime_fixture.h"
#include "tolerance.h"

namespace valvemap::testing {
namespace {

constexpr int kGrid = 300;  // dense grid: 300 x 300 operating points over the domain

// eq 3.8 in vm_real: the exponent's argument C x (up to |C6| x_max = 51) carries x's rounding
// error times 51, plus ~8 roundings of the products and sums.
const double kFlowTolerance = (8.0 + 2.0 * 51.0) * kRealEpsilon;
// The controller-export acceptance: |flow(inverse(q, dp), dp) - q| <= 1e-9 q in double. In float the residual cannot be
// smaller than the rounding of the exponent's argument (51 eps, see above) amplified by the
// flat slope dQ/dx near the top of the range: 1e-5 is 84 eps (measured 2.5e-7).
const double kInverseTolerance = kRealIsDouble ? 1e-9 : 1e-5;
// Newton from the frozen-K start needs at most this many iterations inside the domain
// (measured over the dense grid; VM_INVERSE_MAX_ITERATIONS is the hard cap).
constexpr int kWorstCaseIterationsInDomain = kRealIsDouble ? 7 : 6;

// Periods the first-order solver needs, with the deadbeat-at-K_max gain, to get within 5 % at
// the thesis's low-K point (measured; the thesis reports 12 for its own map and gain).
constexpr int kFirstOrderPeriodsTo95Percent = 3;

double GridValue(double lo, double hi, int i) { return lo + (hi - lo) * i / (kGrid - 1); }

TEST(ValveMapTest, FlowMatchesModifiedOrifice) {
  const ModifiedOrifice model = ThesisOrifice();
  const vm_valve_map map = RuntimeMap(model);
  for (int i = 0; i < kGrid; i += 7) {
    for (int j = 0; j < kGrid; j += 7) {
      const vm_real x = static_cast<vm_real>(GridValue(0, model.domain.x_max_m, i));
      const vm_real dp = static_cast<vm_real>(GridValue(model.domain.dp_min_Pa, model.domain.dp_max_Pa, j));
      vm_real q = -1;
      const vm_status status = vm_flow_from_spool(&map, x, dp, &q);
      EXPECT_EQ(status & ~VM_STATUS_OUT_OF_ZONE, VM_OK);
      const double truth = model.Flow<double>(x, dp);
      if (truth == 0) {
        EXPECT_EQ(q, 0);
      } else {
        ASSERT_TRUE(IsNearRelative(q, truth, kFlowTolerance, "Q(x, dp) [m^3/s]"));
      }
    }
  }
}

TEST(ValveMapTest, PhysicalInvariants) {
  const vm_valve_map map = RuntimeMap(ThesisOrifice());
  vm_real q = -1;
  // Zero flow at zero opening and at zero drop (eq 3.8), flagged for dp <= 0.
  EXPECT_EQ(vm_flow_from_spool(&map, 0, 5e6, &q) & ~VM_STATUS_OUT_OF_ZONE, VM_OK);
  EXPECT_EQ(q, 0);
  EXPECT_EQ(vm_flow_from_spool(&map, 1e-3, 0, &q), VM_STATUS_DP_NONPOSITIVE);
  EXPECT_EQ(q, 0);
  EXPECT_EQ(vm_flow_from_spool(&map, 1e-3, -1e6, &q), VM_STATUS_DP_NONPOSITIVE);
  EXPECT_EQ(q, 0);
  // Rising with opening and with pressure drop.
  vm_real previous = 0;
  for (int i = 1; i <= 40; ++i) {
    vm_flow_from_spool(&map, static_cast<vm_real>(i * 1e-4), 3e6, &q);
    EXPECT_GT(q, previous) << "x = " << i * 0.1 << " mm";
    previous = q;
  }
  previous = 0;
  for (int i = 1; i <= 40; ++i) {
    vm_flow_from_spool(&map, 2e-3, static_cast<vm_real>(i * 0.25e6), &q);
    EXPECT_GT(q, previous) << "dp = " << i * 0.25 << " MPa";
    previous = q;
  }
  // Beyond the spool's travel the opening is clamped.
  vm_real q_max = 0;
  vm_flow_from_spool(&map, map.spool_max_m, 3e6, &q_max);
  EXPECT_EQ(vm_flow_from_spool(&map, 1.0, 3e6, &q) & VM_STATUS_CLAMPED, VM_STATUS_CLAMPED);
  EXPECT_EQ(q, q_max);
}

TEST(ValveMapTest, InverseDenseGridAccuracyAndIterationCount) {
  const ModifiedOrifice model = ThesisOrifice();
  const vm_valve_map map = RuntimeMap(model);
  int worst_iterations = 0;
  double worst_residual = 0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double x_true = GridValue(model.domain.x_min_m, model.domain.x_max_m, i);
      const vm_real dp = static_cast<vm_real>(GridValue(model.domain.dp_min_Pa, model.domain.dp_max_Pa, j));
      const vm_real q = static_cast<vm_real>(model.Flow<double>(x_true, dp));
      vm_real x = -1;
      int32_t iterations = -1;
      const vm_status status = vm_spool_from_flow(&map, q, dp, &x, &iterations);
      // At the full opening the rounded q may exceed Q(x_max): clamped there, flagged.
      const vm_status allowed = i == kGrid - 1 ? VM_STATUS_CLAMPED : VM_OK;
      ASSERT_EQ(status & (VM_STATUS_NOT_CONVERGED | VM_STATUS_CLAMPED | VM_STATUS_INVALID_ARGUMENT) & ~allowed, VM_OK)
          << "q = " << q << " m^3/s, dp = " << dp << " Pa";
      ASSERT_GE(x, map.spool_min_m);
      ASSERT_LE(x, map.spool_max_m);
      const double residual = std::abs(model.Flow<double>(x, dp) - q) / q;
      worst_residual = std::max(worst_residual, residual);
      worst_iterations = std::max(worst_iterations, static_cast<int>(iterations));
    }
  }
  EXPECT_LE(worst_residual, kInverseTolerance) << "worst relative flow residual";
  EXPECT_LE(worst_iterations, kWorstCaseIterationsInDomain);
  EXPECT_GE(worst_iterations, 2) << "the count is measured, not trivially small";
  std::printf("inverse: worst relative residual %.3g, worst iteration count %d (cap %d)\n", worst_residual,
              worst_iterations, VM_INVERSE_MAX_ITERATIONS);
}

TEST(ValveMapTest, InverseEdgeCases) {
  const vm_valve_map map = RuntimeMap(ThesisOrifice());
  vm_real x = -1;
  int32_t iterations = -1;
  // q = 0: spool at null, exactly, no iteration.
  EXPECT_EQ(vm_spool_from_flow(&map, 0, 3e6, &x, &iterations) & ~VM_STATUS_OUT_OF_ZONE, VM_OK);
  EXPECT_EQ(x, 0);
  EXPECT_EQ(iterations, 0);
  // More flow than the full opening gives: the full opening, flagged.
  EXPECT_EQ(vm_spool_from_flow(&map, 1.0, 3e6, &x, &iterations) & VM_STATUS_CLAMPED, VM_STATUS_CLAMPED);
  EXPECT_EQ(x, map.spool_max_m);
  // dp <= 0 and NaN: null spool, flagged.
  EXPECT_EQ(vm_spool_from_flow(&map, 1e-4, 0, &x, 0), VM_STATUS_DP_NONPOSITIVE);
  EXPECT_EQ(x, map.spool_min_m);
  EXPECT_EQ(vm_spool_from_flow(&map, NAN, 3e6, &x, 0), VM_STATUS_NONFINITE_INPUT);
  EXPECT_EQ(x, map.spool_min_m);
  // A request outside the data domain is solved and flagged.
  EXPECT_EQ(vm_spool_from_flow(&map, 1e-4, 15e6, &x, 0) & VM_STATUS_OUT_OF_ZONE, VM_STATUS_OUT_OF_ZONE);
  // NULL parameters.
  EXPECT_EQ(vm_spool_from_flow(0, 1e-4, 3e6, &x, 0), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(x, 0);
}

// The thesis's first-order solver (Sec. 5.3): first step of eq 5.10, stability and convergence.
TEST(FirstOrderInverseTest, FirstStepStabilityAndConvergence) {
  const ModifiedOrifice model = ThesisOrifice();
  const vm_valve_map map = RuntimeMap(model);
  const vm_real period = static_cast<vm_real>(thesis::kControlPeriod_s);
  const vm_first_order_inverse_params thesis_gain = {static_cast<vm_real>(thesis::kFirstOrderSolverGain), period};
  // eqs 5.9-5.10: from x = 0 the first step is (Q/sqrt(dP)) K_s dT = 4.2426e-7 K_s = 0.5 mm; the
  // thesis rounds K_s to 1.18e6, hence 0.5006 mm.
  vm_first_order_inverse_state state = {0};
  vm_real x = -1;
  vm_first_order_inverse_step(&map, &thesis_gain, &state, static_cast<vm_real>(thesis::kFirstOrderHighKFlow_m3_per_s),
                              static_cast<vm_real>(thesis::kFirstOrderHighKDrop_Pa), &x);
  constexpr double kSizingTolerance = 0.002;  // K_s rounded to 3 digits by the thesis
  EXPECT_TRUE(IsNearRelative(x, thesis::kFirstOrderFirstStep_m, kSizingTolerance, "x after 1 step [m]"));

  // The rectangular rule is stable while K_s dT K < 2 (eq 5.5 sampled). The thesis sized K_s on
  // its low-flow map; the large-flow map's K at small openings, (C1 + C2) dP + C4 + C5 at x = 0,
  // is 3.5e-3 at the thesis's low-K point (8e-5 m^3/s, 3.5 MPa): K_s dT K = 4.1, so the thesis
  // gain makes the loop bang between the spool limits instead of converging.
  const vm_real q = static_cast<vm_real>(thesis::kFirstOrderLowKFlow_m3_per_s);
  const vm_real dp = static_cast<vm_real>(thesis::kFirstOrderLowKDrop_Pa);
  vm_real x_solution = 0;
  vm_spool_from_flow(&map, q, dp, &x_solution, 0);
  state.x_m = 0;
  for (int k = 0; k < 100; ++k) vm_first_order_inverse_step(&map, &thesis_gain, &state, q, dp, &x);
  EXPECT_GT(std::abs(x - x_solution), 0.5 * x_solution) << "thesis gain on this map: no convergence";

  // Deadbeat at the largest K of the domain (x = 0, dP = dP_max): K_s = 1 / (dT K_max) is stable
  // everywhere. Periods until the error is down to 5 % (the thesis's 95 % criterion; it reports
  // 12 ms for its own map):
  const auto& c = model.c;
  const double k_max = (c[0] + c[1]) * model.domain.dp_max_Pa + c[3] + c[4];
  const vm_first_order_inverse_params stable_gain = {static_cast<vm_real>(1.0 / (thesis::kControlPeriod_s * k_max)),
                                                     period};
  state.x_m = 0;
  int periods_95 = 0;
  for (int k = 1; k <= 1000 && periods_95 == 0; ++k) {
    vm_first_order_inverse_step(&map, &stable_gain, &state, q, dp, &x);
    if (std::abs(x - x_solution) <= 0.05 * x_solution) periods_95 = k;
  }
  EXPECT_EQ(periods_95, kFirstOrderPeriodsTo95Percent);
  for (int k = 0; k < 500; ++k) vm_first_order_inverse_step(&map, &stable_gain, &state, q, dp, &x);
  EXPECT_TRUE(IsNearRelative(x, x_solution, 64 * kRealEpsilon, "first-order fixed point [m]"));
}

}  // namespace
}  // namespace valvemap::testing

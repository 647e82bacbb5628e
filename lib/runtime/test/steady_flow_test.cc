// vm_steady_flow_step (runtime/steady_flow.h): the gate opens after exactly window_s of still
// signals, closes on a step beyond the tolerance and stays shut for non-finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/runtime.h"

namespace valvemap::testing {
namespace {

constexpr double kPeriod_s = 1e-3;
const vm_steady_flow_gate kGate = {static_cast<vm_real>(0.05), static_cast<vm_real>(0.05)};

// Periods of constant (x, q) until the gate opens; -1 when it has not after `limit`.
int PeriodsUntilSteady(vm_steady_flow_state* state, double x, double q, int limit) {
  for (int k = 1; k <= limit; ++k) {
    if (vm_steady_flow_step(&kGate, state, static_cast<vm_real>(x), static_cast<vm_real>(q),
                            static_cast<vm_real>(kPeriod_s))) {
      return k;
    }
  }
  return -1;
}

TEST(SteadyFlowTest, OpensAfterTheWindowOfStillSignals) {
  vm_steady_flow_state state{};
  // The held time counts from the first period: 0.05 s at 1 ms is 50 periods (one period of
  // round-off either way in float).
  const int periods = PeriodsUntilSteady(&state, 1e-3, 2e-4, 1000);
  EXPECT_NEAR(periods, 50, 1);
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(1e-3), static_cast<vm_real>(2e-4),
                                static_cast<vm_real>(kPeriod_s)),
            1);
}

TEST(SteadyFlowTest, AStepBeyondTheToleranceClosesItAndSmallNoiseDoesNot) {
  vm_steady_flow_state state{};
  ASSERT_GT(PeriodsUntilSteady(&state, 1e-3, 2e-4, 1000), 0);
  // 3 % below the mean: inside the 5 % tolerance, still steady.
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(1e-3), static_cast<vm_real>(0.97 * 2e-4),
                                static_cast<vm_real>(kPeriod_s)),
            1);
  // A flow step of 20 %: closed at once, open again a window after the means have caught up.
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(1e-3), static_cast<vm_real>(2.4e-4),
                                static_cast<vm_real>(kPeriod_s)),
            0);
  // The mean m approaches 2.4e-4 from 2e-4 by 1/50 a period; the flow is within 5 % of it once
  // m >= 2.4e-4 / 1.05, after ln(0.4 / (2.4 - 2.4 / 1.05)) / -ln(1 - 1/50) = 62 periods (one
  // already taken by the step), then the window of 50: 111-112 periods.
  const int reopened = PeriodsUntilSteady(&state, 1e-3, 2.4e-4, 1000);
  EXPECT_NEAR(reopened, 111.5, 1.5);
  // An opening step closes it too.
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(1.2e-3), static_cast<vm_real>(2.4e-4),
                                static_cast<vm_real>(kPeriod_s)),
            0);
}

TEST(SteadyFlowTest, NonFiniteInputsAndUnusableGatesKeepItShut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  vm_steady_flow_state state{};
  ASSERT_GT(PeriodsUntilSteady(&state, 1e-3, 2e-4, 1000), 0);
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(nan), static_cast<vm_real>(2e-4),
                                static_cast<vm_real>(kPeriod_s)),
            0);
  EXPECT_EQ(state.held_s, 0);  // reset: a full window again before it opens
  EXPECT_NEAR(PeriodsUntilSteady(&state, 1e-3, 2e-4, 1000), 50, 1);
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, static_cast<vm_real>(1e-3), static_cast<vm_real>(inf),
                                static_cast<vm_real>(kPeriod_s)),
            0);
  const vm_steady_flow_gate bad_tolerance = {static_cast<vm_real>(0.05), static_cast<vm_real>(1.5)};
  const vm_steady_flow_gate bad_window = {static_cast<vm_real>(nan), static_cast<vm_real>(0.05)};
  EXPECT_EQ(vm_steady_flow_step(&bad_tolerance, &state, 1, 1, static_cast<vm_real>(kPeriod_s)), 0);
  EXPECT_EQ(vm_steady_flow_step(&bad_window, &state, 1, 1, static_cast<vm_real>(kPeriod_s)), 0);
  EXPECT_EQ(vm_steady_flow_step(&kGate, nullptr, 1, 1, static_cast<vm_real>(kPeriod_s)), 0);
  EXPECT_EQ(vm_steady_flow_step(&kGate, &state, 1, 1, 0), 0);
  // No flow is never steady (the relative tolerance has nothing to scale).
  vm_steady_flow_state still{};
  EXPECT_EQ(PeriodsUntilSteady(&still, 1e-3, 0.0, 200), -1);
}

}  // namespace
}  // namespace valvemap::testing

// Step figures against analytic truths.
#include "proof/step_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tolerance.h"

namespace valvemap::proof {
namespace {

using valvemap::testing::IsNearAbsolute;
using valvemap::testing::IsNearRelative;

// First-order response y = 1 - exp(-(t - t0) / tau), sampled at 1 ms: rise time tau ln 9,
// 2 % settling tau ln 50, no overshoot. Linear interpolation between 1 ms samples of an
// exponential with tau = 0.1 s is off by at most dt^2 / (8 tau) = 1.25e-6 s per crossing.
TEST(StepMetrics, FirstOrderResponse) {
  constexpr double kTau_s = 0.1, kStepTime_s = 0.2, kDt_s = 1e-3;
  constexpr double kInterpolation_s = 1e-5;  // >= 2 x 1.25e-6 s, plus the settling sample's 1 ms grid below
  std::vector<double> t, y;
  for (int k = 0; k <= 3000; ++k) {
    t.push_back(k * kDt_s);
    y.push_back(t.back() < kStepTime_s ? 0.0 : 2e-3 * (1.0 - std::exp(-(t.back() - kStepTime_s) / kTau_s)));
  }
  const StepMetrics m = MeasureStep(t, y, kStepTime_s, 0.0, 2e-3);
  EXPECT_TRUE(m.rose);
  EXPECT_TRUE(IsNearAbsolute(m.rise_time_s, kTau_s * std::log(9.0), kInterpolation_s, "rise time [s]"));
  EXPECT_TRUE(IsNearAbsolute(m.settling_time_s, kTau_s * std::log(50.0), kDt_s, "settling time [s]"));
  // The final value is the mean of the last 10 %: the response's last samples pass it by 1e-10 %.
  EXPECT_TRUE(IsNearAbsolute(m.overshoot_pct, 0.0, 1e-6, "overshoot [%]"));
  // The record ends 28 tau after the step: the final value is 1 - e^-25 of the command.
  EXPECT_TRUE(IsNearAbsolute(m.steady_state_error_pct, 0.0, 1e-6, "steady-state error [%]"));
}

// A response that settles at 90 % of the command and overshoots it by 20 % of its change.
TEST(StepMetrics, OvershootAndSteadyStateError) {
  std::vector<double> t, y;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(k * 1e-3);
    y.push_back(k < 100 ? 0.0 : k < 200 ? 1.08 : 0.9);  // 1.08 = 0.9 x 1.2
  }
  const StepMetrics m = MeasureStep(t, y, 0.1, 0.0, 1.0);
  EXPECT_TRUE(IsNearRelative(m.overshoot_pct, 20.0, 1e-9, "overshoot [%]"));
  EXPECT_TRUE(IsNearRelative(m.steady_state_error_pct, 10.0, 1e-9, "steady-state error [%]"));
  EXPECT_TRUE(IsNearAbsolute(m.settling_time_s, 0.1, 1e-12, "settling time [s]"));
}

}  // namespace
}  // namespace valvemap::proof

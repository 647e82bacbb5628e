#include "stage/lti_simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stage/main_stage.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;

// Exact discretisation reproduces the continuous step response at the samples up to rounding.
constexpr double kExactTolerance = 1e-12;
// The companion form of the stiff spool model (poles -0.2 and -8.4e4 rad/s) loses a few digits.
constexpr double kStiffTolerance = 1e-9;

std::vector<double> Step(std::size_t n, std::size_t at) {
  std::vector<double> u(n, 0.0);
  for (std::size_t k = at; k < n; ++k) u[k] = 1.0;
  return u;
}

TEST(LtiSimulationTest, FirstOrderStepIsExactAtTheSamples) {
  const double gain = 2.5, tau = 0.05, ts = 0.01;
  const std::vector<double> y = SimulateResponse({{gain}, {tau, 1.0}}, Step(100, 1), ts);
  EXPECT_EQ(y[0], 0.0);
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double t = static_cast<double>(k - 1) * ts;  // the input switched at sample 1
    EXPECT_TRUE(IsNearAbsolute(y[k], gain * (1.0 - std::exp(-t / tau)), kExactTolerance, "y [1]"));
  }
}

TEST(LtiSimulationTest, FractionalDeadTimeIsExact) {
  const double tau = 0.05, ts = 0.01, delay = 2.5 * ts;
  const std::vector<double> y = SimulateResponse({{1.0}, {tau, 1.0}}, Step(60, 1), ts, delay);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double since = static_cast<double>(k) * ts - (ts + delay);  // delayed switching instant
    const double expected = since > 0.0 ? 1.0 - std::exp(-since / tau) : 0.0;
    EXPECT_TRUE(IsNearAbsolute(y[k], expected, kExactTolerance, "y [1] at sample " + std::to_string(k)));
  }
}

TEST(LtiSimulationTest, StartsAtRestAtTheFirstInput) {
  const std::vector<double> u(10, 3.0);
  const std::vector<double> y = SimulateResponse({{2.0}, {0.1, 1.0}}, u, 0.01);
  for (double value : y) EXPECT_TRUE(IsNearAbsolute(value, 6.0, kExactTolerance, "y [1]"));
}

TEST(LtiSimulationTest, RestLevelOverridesANoisyFirstSample) {
  std::vector<double> u(10, 1.0);
  u[0] = 5.0;  // a spike in the first sample of a measured input
  const std::vector<double> from_spike = SimulateResponse({{1.0}, {0.1, 1.0}}, u, 0.01);
  const std::vector<double> from_rest = SimulateResponse({{1.0}, {0.1, 1.0}}, u, 0.01, 0.0, 1.0);
  EXPECT_TRUE(IsNearAbsolute(from_spike[0], 5.0, kExactTolerance, "y [1]"));
  // At rest at 1 the spike is one held sample: y(T) = 1 + 4 (1 - e^{-T/tau}).
  EXPECT_TRUE(IsNearAbsolute(from_rest[0], 1.0, kExactTolerance, "y [1]"));
  EXPECT_TRUE(IsNearAbsolute(from_rest[1], 1.0 + 4.0 * (1.0 - std::exp(-0.1)), kExactTolerance, "y [1]"));
}

TEST(LtiSimulationTest, ThesisSpoolStepMatchesTheTwoPoleSolution) {
  const MainStageModel stage = ThesisMainStage();
  const TransferFunction g = stage.PositionFromPressure();
  const double dp = 1e5, ts = 0.01;
  std::vector<double> u = Step(2000, 1);
  for (double& v : u) v *= dp;
  const std::vector<double> x = SimulateResponse(g, u, ts);
  const double disc = std::sqrt(stage.beta_Ns_per_m * stage.beta_Ns_per_m - 4.0 * stage.m_kg * stage.k_N_per_m);
  const double p1 = (-stage.beta_Ns_per_m + disc) / (2.0 * stage.m_kg);
  const double p2 = (-stage.beta_Ns_per_m - disc) / (2.0 * stage.m_kg);
  const double final = stage.pilot_area_m2 * dp / stage.k_N_per_m;
  for (std::size_t k = 1; k < x.size(); k += 37) {
    const double t = static_cast<double>(k - 1) * ts;
    const double expected = final * (1.0 - (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p2 - p1));
    EXPECT_TRUE(IsNearAbsolute(x[k], expected, kStiffTolerance * final, "x [m]"));
  }
}

}  // namespace
}  // namespace valvemap

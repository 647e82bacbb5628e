// The centred least-squares slope against analytic derivatives.
#include "signal/centred_slope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;
using valvemap::testing::IsNearRelative;

// The centred least-squares slope is exact on a straight line (interior and truncated ends).
TEST(CentredSlope, ExactOnAStraightLine) {
  std::vector<double> angle;
  for (int k = 0; k < 500; ++k) angle.push_back(0.3 + 0.25 * k * 1e-3);
  for (const double slope : CentredSlope(angle, 1e-3, 100)) {
    EXPECT_TRUE(IsNearAbsolute(slope, 0.25, 1e-9, "slope [rad/s]"));
  }
}

// On a sinusoid of angular frequency w the slope of a window of length T reads the derivative
// times 3 (sin u - u cos u) / u^3, u = w T / 2: 0.3 Hz with a 0.2 s window gives 0.99646.
TEST(CentredSlope, SinusoidGain) {
  const double w = 2.0 * M_PI * 0.3;
  std::vector<double> angle;
  for (int k = 0; k < 5000; ++k) angle.push_back(0.15 * std::sin(w * k * 1e-3));
  const std::vector<double> slope = CentredSlope(angle, 1e-3, 100);
  const double u = w * 0.2 / 2.0;
  const double gain = 3.0 * (std::sin(u) - u * std::cos(u)) / (u * u * u);
  // Discrete window (201 samples) against the continuous formula: O((dt / T)^2) = 2.5e-5 relative.
  constexpr double kDiscreteWindow = 1e-4;
  EXPECT_TRUE(
      IsNearRelative(slope[2000], 0.15 * w * std::cos(w * 2.0) * gain, kDiscreteWindow, "slope at 2 s [rad/s]"));
}

}  // namespace
}  // namespace valvemap

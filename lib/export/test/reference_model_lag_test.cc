// The feedforward's preview time: the mean delay of the discrete reference model, against the
// closed form of a ZOH-discretised second-order model and against the delay a slow sinusoid
// shows through it.
#include "export/reference_model_lag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stage/lti_simulation.h"
#include "tolerance.h"

namespace valvemap {
namespace {

// The thesis's eq 2.39 reduction of the reference loop (docs/runtime.md: 3303 / (s^2 + 200.2 s + 3344)).
constexpr double kA1 = 200.2, kA0 = 3344.0, kNumerator = 3303.0;
constexpr double kPeriod_s = 1e-3;

vm_spool_controller ReferenceModel() {
  const DiscreteSystem d = DiscretiseZoh(TransferFunction{{kNumerator}, {1.0, kA1, kA0}}, kPeriod_s);
  vm_spool_controller s{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) s.a[i][j] = d.phi(i, j);
    s.b[i] = d.gamma_late(i);
    s.c[i] = d.c(i);
  }
  s.period_s = kPeriod_s;
  return s;
}

// ZOH keeps the step response at the samples, so the discrete centroid T sum_k (1 - S_k) is the
// left Riemann sum of the continuous one, a1 / a0: Euler-Maclaurin gives a1 / a0 + T / 2 with the
// next term T^4 a0 a1 / 720 = 9e-10 s.
TEST(ReferenceModelLag, IsTheContinuousCentroidPlusHalfAPeriod) {
  constexpr double kEulerMaclaurinRemainder_s = 1e-9;
  EXPECT_TRUE(testing::IsNearAbsolute(ReferenceModelLag_s(ReferenceModel()), kA1 / kA0 + kPeriod_s / 2,
                                      kEulerMaclaurinRemainder_s, "T_p [s]"));
}

// A 0.2 Hz command comes out of the model delayed by its phase delay, atan(a1 w / (a0 - w^2)) / w
// plus the hold's T / 2: the output's zero crossing shows it to the crossing's interpolation
// (1e-6 s). T_p, the zero-frequency limit, is within 0.1 ms of it (the O(w^2) terms: 8.4e-5 s,
// 0.14 % of the lag, is what the preview leaves at 0.2 Hz).
TEST(ReferenceModelLag, IsTheDelayOfASlowSinusoid) {
  const vm_spool_controller s = ReferenceModel();
  const double lag = ReferenceModelLag_s(s);
  const double w = 2 * std::numbers::pi * 0.2;
  double z[2] = {0, 0}, previous = 0;
  const double gain = kNumerator / kA0;
  double crossing = -1;
  for (int k = 0; k < 20000 && crossing < 0; ++k) {
    const double t = k * kPeriod_s;
    const double y = (s.c[0] * z[0] + s.c[1] * z[1]) / gain;
    // The crossing of the output after 3 periods of the command (the start transient decayed).
    if (t > 15.0 && previous < 0 && y >= 0) crossing = t - kPeriod_s * y / (y - previous);
    previous = y;
    const double r = std::sin(w * t);
    const double z0 = s.a[0][0] * z[0] + s.a[0][1] * z[1] + s.b[0] * r;
    const double z1 = s.a[1][0] * z[0] + s.a[1][1] * z[1] + s.b[1] * r;
    z[0] = z0, z[1] = z1;
  }
  ASSERT_GT(crossing, 0);
  // The command crosses zero upwards at t = 15 s (3 periods); the model's output T_p later.
  const double phase_delay = std::atan2(kA1 * w, kA0 - w * w) / w + kPeriod_s / 2;
  constexpr double kCrossingTolerance_s = 1e-6;
  EXPECT_TRUE(
      testing::IsNearAbsolute(crossing - 15.0, phase_delay, kCrossingTolerance_s, "delay of the 0.2 Hz output [s]"));
  constexpr double kLowFrequencyTerms_s = 1e-4;
  EXPECT_TRUE(testing::IsNearAbsolute(lag, phase_delay, kLowFrequencyTerms_s, "T_p against the 0.2 Hz delay [s]"));
}

TEST(ReferenceModelLag, IsZeroWithoutADcGain) {
  vm_spool_controller s = ReferenceModel();
  s.a[0][0] = 1, s.a[0][1] = 0, s.a[1][0] = 0, s.a[1][1] = 1;  // I - A singular
  EXPECT_EQ(ReferenceModelLag_s(s), 0.0);
  s = ReferenceModel();
  s.c[0] = s.c[1] = 0;
  EXPECT_EQ(ReferenceModelLag_s(s), 0.0);
}

}  // namespace
}  // namespace valvemap

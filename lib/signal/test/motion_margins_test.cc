// Which velocity samples are kept: record ends, stops and reversals with their margins.
#include "signal/motion_margins.h"

#include <gtest/gtest.h>

#include <vector>

namespace valvemap {
namespace {

// A reversal between samples 99 and 100 (v = +1 then -1), h = 5: the 5 samples at each end
// go, and every sample within one window (11 samples) of sample 100, the event: 89..111.
TEST(TrustedMotion, DropsRecordEndsAndOneWindowAroundAReversal) {
  std::vector<double> v(200, 1.0);
  for (std::size_t k = 100; k < 200; ++k) v[k] = -1.0;
  const MotionMargins m = TrustedMotion(v, 0.01, 5);
  EXPECT_EQ(m.dropped_ends, 10u);
  EXPECT_EQ(m.dropped_events, 23u);
  for (std::size_t k = 0; k < 200; ++k) {
    const bool expected = k >= 5 && k < 195 && (k < 89 || k > 111);
    EXPECT_EQ(m.keep[k], expected) << "sample " << k;
  }
}

// A stop (|v| <= 3 x noise) from sample 50 to 59: it and a window each side go (39..70).
TEST(TrustedMotion, DropsAStopAndOneWindowEachSide) {
  std::vector<double> v(120, 0.5);
  for (std::size_t k = 50; k < 60; ++k) v[k] = 0.02;  // under 3 x 0.01
  const MotionMargins m = TrustedMotion(v, 0.01, 5);
  EXPECT_EQ(m.dropped_ends, 10u);
  EXPECT_EQ(m.dropped_events, 32u);  // 39..70
  EXPECT_TRUE(m.keep[38]);
  EXPECT_FALSE(m.keep[39]);
  EXPECT_FALSE(m.keep[70]);
  EXPECT_TRUE(m.keep[71]);
}

// A record at rest whose noise crosses the threshold now and then keeps nothing: each
// excursion is shorter than two windows.
TEST(TrustedMotion, KeepsNothingOfNoiseExcursionsAtRest) {
  std::vector<double> v(100, 0.0);
  v[30] = 0.05;
  v[31] = 0.04;
  v[60] = -0.05;
  const MotionMargins m = TrustedMotion(v, 0.01, 3);
  EXPECT_EQ(m.dropped_ends + m.dropped_events, 100u);
}

}  // namespace
}  // namespace valvemap

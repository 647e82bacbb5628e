#include "signal/noise_source.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;

TEST(NoiseSource, NormalDeviatesHaveUnitVariance) {
  NoiseSource noise(42, 0);
  constexpr int kCount = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kCount; ++i) {
    const double z = noise.Normal();
    sum += z;
    sum_sq += z * z;
  }
  const double mean = sum / kCount, variance = sum_sq / kCount - mean * mean;
  // Five standard errors: the mean's is 1/sqrt(N), the variance's sqrt(2/N).
  EXPECT_TRUE(IsNearAbsolute(mean, 0.0, 5.0 / std::sqrt(kCount), "mean"));
  EXPECT_TRUE(IsNearAbsolute(variance, 1.0, 5.0 * std::sqrt(2.0 / kCount), "variance"));
}

TEST(NoiseSource, StreamsAreReproducibleAndDistinct) {
  NoiseSource a(1, 0), b(1, 0), c(1, 1), d(2, 0);
  const double first = a.Normal();
  EXPECT_EQ(first, b.Normal());
  EXPECT_NE(first, c.Normal());
  EXPECT_NE(first, d.Normal());
  for (int i = 0; i < 1000; ++i) {
    const double u = a.Uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

}  // namespace
}  // namespace valvemap

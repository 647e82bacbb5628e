#include "signal/delay_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;

constexpr double kPeriod = 0.005;  // 200 Hz sampling [s]
// Sub-sample accuracy: with 2 % white noise on both signals, the Cramer-Rao bound of a delay
// estimate, sigma^2 = noise variance / sum of the squared per-sample slopes, is 0.08 samples
// for these 6000 samples; allow 3 sigma (0.25 sample), a quarter of the
// one-sample accuracy a delay estimate must reach to place the lag within a sample.
constexpr double kSubSampleTolerance = 0.25 * kPeriod;

// Two sines (0.16 Hz as in the thesis's dynamic test, plus 0.41 Hz so the correlation has one
// peak), delayed by `delay` s, with seeded Gaussian noise of 2 % of the amplitude.
struct Pair {
  std::vector<double> reference;
  std::vector<double> delayed;
};
constexpr double kNoise = 0.02;  // standard deviation, 2 % of the main sine's amplitude
Pair MakePair(double delay, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, kNoise);
  const auto signal = [](double t) {
    return std::sin(2 * std::numbers::pi * 0.16 * t) + 0.3 * std::sin(2 * std::numbers::pi * 0.41 * t + 1);
  };
  Pair pair;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * kPeriod;
    pair.reference.push_back(signal(t) + noise(rng));
    pair.delayed.push_back(signal(t - delay) + noise(rng));
  }
  return pair;
}

TEST(EstimateDelayTest, RecoversPositiveSubSampleDelay) {
  const double delay = 0.0437;  // 8.74 samples
  const Pair pair = MakePair(delay, 6000, 1);
  const auto estimate = EstimateDelay(pair.reference, pair.delayed, kPeriod, 0.5);
  ASSERT_TRUE(estimate) << estimate.error().message;
  EXPECT_TRUE(IsNearAbsolute(estimate->delay_s, delay, kSubSampleTolerance, "delay [s]"));
  EXPECT_TRUE(IsNearAbsolute(estimate->lag_samples, delay / kPeriod, 0.25, "lag [samples]"));
  EXPECT_GT(estimate->correlation, 0.99);
  EXPECT_FALSE(estimate->at_search_limit);
}

TEST(EstimateDelayTest, RecoversNegativeDelay) {
  const double delay = -0.1213;
  const Pair pair = MakePair(delay, 6000, 2);
  const auto estimate = EstimateDelay(pair.reference, pair.delayed, kPeriod, 0.5);
  ASSERT_TRUE(estimate);
  EXPECT_TRUE(IsNearAbsolute(estimate->delay_s, delay, kSubSampleTolerance, "delay [s]"));
}

TEST(EstimateDelayTest, FlagsPeakAtSearchLimit) {
  const Pair pair = MakePair(0.3, 6000, 3);
  const auto estimate = EstimateDelay(pair.reference, pair.delayed, kPeriod, 0.1);
  ASSERT_TRUE(estimate);
  EXPECT_TRUE(estimate->at_search_limit);
  EXPECT_TRUE(IsNearAbsolute(estimate->delay_s, 0.1, 1e-12, "delay clipped to the limit [s]"));
}

TEST(EstimateDelayTest, RefusesConstantAndShortSignals) {
  const std::vector<double> flat(100, 1.0);
  const auto constant = EstimateDelay(flat, flat, kPeriod, 0.05);
  ASSERT_FALSE(constant);
  EXPECT_EQ(constant.error().message, "a constant signal has no delay to estimate");
  const Pair pair = MakePair(0.01, 100, 4);
  const auto short_signal = EstimateDelay(pair.reference, pair.delayed, kPeriod, 0.5);
  ASSERT_FALSE(short_signal);
  EXPECT_EQ(short_signal.error().message, "expected at least 404 samples to search delays up to 0.500000 s, got 100");
}

TEST(UniformSamplePeriodTest, MeanStepOrError) {
  const std::vector<double> t{0.0, 0.001, 0.002, 0.003};
  const auto period = UniformSamplePeriod(t, "run.csv");
  ASSERT_TRUE(period);
  EXPECT_TRUE(IsNearAbsolute(*period, 0.001, 1e-15, "period [s]"));
  const std::vector<double> gapped{0.0, 0.001, 0.002, 0.004};
  const auto error = UniformSamplePeriod(gapped, "run.csv");
  ASSERT_FALSE(error);
  EXPECT_EQ(error.error().message,
            "run.csv: expected uniform sampling for delay estimation (steps from 0.001000 s to "
            "0.002000 s)");
}

TEST(AdvanceBySamplesTest, InterpolatesAndMarksOutside) {
  const std::vector<double> ramp{0.0, 10.0, 20.0, 30.0, 40.0};
  const std::vector<double> advanced = AdvanceBySamples(ramp, 2.5);
  EXPECT_DOUBLE_EQ(advanced[0], 25.0);
  EXPECT_DOUBLE_EQ(advanced[1], 35.0);
  EXPECT_TRUE(std::isnan(advanced[2]));
  const std::vector<double> back = AdvanceBySamples(ramp, -1.0);
  EXPECT_TRUE(std::isnan(back[0]));
  EXPECT_DOUBLE_EQ(back[4], 30.0);
}

}  // namespace
}  // namespace valvemap

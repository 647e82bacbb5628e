#include "signal/mains_removal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

// A step response (first order, 5 ms) plus 60 Hz hum and its second harmonic, 0.1 s at 10 kHz
// (thesis Sec. 2.2.2: primary-stage pressures).
struct Record {
  std::vector<double> clean, noisy, shape_step, shape_lag;
};

constexpr double kTs = 1e-4;
constexpr double kHum = 2e4;       // Pa, fundamental amplitude
constexpr double kHarmonic = 5e3;  // Pa, second harmonic

Record MakeRecord(double frequency) {
  Record r;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * kTs;
    const double step = t >= 0.01 ? 1.0 : 0.0;
    const double lag = step * (1.0 - std::exp(-(t - 0.01) / 0.005));
    r.shape_step.push_back(step);
    r.shape_lag.push_back(lag);
    r.clean.push_back(1e5 * lag + 3e4);
    r.noisy.push_back(r.clean.back() + kHum * std::sin(2 * std::numbers::pi * frequency * t + 0.4) +
                      kHarmonic * std::cos(2 * std::numbers::pi * 2 * frequency * t));
  }
  return r;
}

TEST(MainsRemovalTest, RemovesHumAndKeepsTheStep) {
  Record r = MakeRecord(60.0);
  const Expected<MainsEstimate> estimate = RemoveMains(r.noisy, kTs, {r.shape_step, r.shape_lag});
  ASSERT_TRUE(estimate.has_value()) << estimate.error().message;
  EXPECT_EQ(estimate->frequency_Hz, 60.0);  // chosen over 50 Hz
  // The nuisance columns span the step exactly: the hum is recovered to rounding.
  constexpr double kRecoveryTolerance = 1e-6;
  EXPECT_TRUE(IsNearRelative(estimate->amplitudes[0], kHum, kRecoveryTolerance, "60 Hz amplitude [Pa]"));
  EXPECT_TRUE(IsNearRelative(estimate->amplitudes[1], kHarmonic, kRecoveryTolerance, "120 Hz amplitude [Pa]"));
  for (std::size_t k = 0; k < r.clean.size(); k += 50) {
    EXPECT_TRUE(IsNearAbsolute(r.noisy[k], r.clean[k], kRecoveryTolerance * kHum, "dP after removal [Pa]"));
  }
}

TEST(MainsRemovalTest, FiftyHertzIsDetected) {
  Record r = MakeRecord(50.0);
  const Expected<MainsEstimate> estimate = RemoveMains(r.noisy, kTs, {r.shape_step, r.shape_lag});
  ASSERT_TRUE(estimate.has_value());
  EXPECT_EQ(estimate->frequency_Hz, 50.0);
}

TEST(MainsRemovalTest, RecordShorterThanOnePeriodIsBadInput) {
  std::vector<double> signal(100, 1.0);  // 10 ms < 1/60 s
  MainsRemovalOptions options;
  options.frequency_Hz = 60.0;
  const Expected<MainsEstimate> estimate = RemoveMains(signal, kTs, {}, options);
  ASSERT_FALSE(estimate.has_value());
  EXPECT_EQ(estimate.error().kind, Error::Kind::kBadInput);
}

}  // namespace
}  // namespace valvemap

#include "signal/step_features.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kTs = 0.01;

// Unit step at 1 s, first-order response gain 2 and time constant tau, `duration` seconds.
void FirstOrder(double tau, double duration, std::vector<double>& u, std::vector<double>& y) {
  u.clear();
  y.clear();
  for (int k = 0; k * kTs <= duration; ++k) {
    const double t = k * kTs, on = t >= 1.0 ? 1.0 : 0.0;
    u.push_back(on);
    y.push_back(on * 2.0 * (1.0 - std::exp(-(t - 1.0) / tau)));
  }
}

TEST(StepFeaturesTest, GainAndTimeConstantOfAFirstOrderStep) {
  std::vector<double> u, y;
  FirstOrder(0.5, 10.0, u, y);
  const Expected<StepFeatures> features = ExtractStepFeatures(u, y, kTs, "step.csv");
  ASSERT_TRUE(features.has_value()) << features.error().message;
  // The final value is averaged over the last second, 18 time constants in: exact to 1e-7.
  EXPECT_TRUE(IsNearRelative(features->gain, 2.0, 1e-7, "gain"));
  // 63.2 % is reached within one sample of tau.
  EXPECT_TRUE(IsNearAbsolute(features->t63_s, 0.5, kTs, "t63 [s]"));
  EXPECT_TRUE(IsNearAbsolute(features->step_time_s, 1.0, 1e-12, "step time [s]"));
}

TEST(StepFeaturesTest, BadStepsAreRefusedWithTheirReason) {
  std::vector<double> u, y;
  FirstOrder(8.0, 12.0, u, y);
  Expected<StepFeatures> features = ExtractStepFeatures(u, y, kTs, "slow.csv");
  ASSERT_FALSE(features.has_value());
  EXPECT_NE(features.error().message.find("slow.csv: the response does not settle within the record"),
            std::string::npos)
      << features.error().message;

  FirstOrder(5.0, 3.0, u, y);
  features = ExtractStepFeatures(u, y, kTs, "short.csv");
  ASSERT_FALSE(features.has_value());
  EXPECT_NE(features.error().message.find("is shorter than the time constant"), std::string::npos)
      << features.error().message;

  FirstOrder(0.5, 10.0, u, y);
  std::fill(y.begin(), y.end(), 0.7);
  features = ExtractStepFeatures(u, y, kTs, "flat.csv");
  ASSERT_FALSE(features.has_value());
  EXPECT_EQ(features.error().message, "flat.csv: the response is flat (no output change after the step)");

  std::fill(u.begin(), u.end(), 1.0);
  features = ExtractStepFeatures(u, y, kTs, "hold.csv");
  ASSERT_FALSE(features.has_value());
  EXPECT_EQ(features.error().message, "hold.csv: no step in the input (the command is flat)");
}

TEST(StepFeaturesTest, PlateausOfAStaircase) {
  std::vector<double> u;
  for (int level = 0; level < 4; ++level) u.insert(u.end(), 50, 0.5 * level);
  u.insert(u.end(), 2, 9.0);  // too short to count
  const std::vector<InputPlateau> plateaus = FindInputPlateaus(u, 0.01, 4);
  ASSERT_EQ(plateaus.size(), 4u);
  for (int level = 0; level < 4; ++level) {
    EXPECT_EQ(plateaus[level].begin, 50u * level);
    EXPECT_EQ(plateaus[level].end, 50u * (level + 1));
    EXPECT_TRUE(IsNearAbsolute(plateaus[level].level, 0.5 * level, 1e-12, "level [V]"));
  }
}

}  // namespace
}  // namespace valvemap

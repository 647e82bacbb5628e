// The velocity of a sampled LVDT against an analytic cylinder stroke: noise estimate, window
// choice, error against the predicted error, and the exact error texts.
#include "signal/velocity_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sampled_lvdt.h"
#include "signal/position_noise.h"
#include "signal/velocity_window.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;
using testing::SampledLvdt;

// A sine stroke: 40 mm amplitude at 0.1 Hz about 50 mm, 60 s at 100 Hz (6001 samples), read by
// a 10 um-noise, 5 um-step LVDT.
constexpr double kAmplitude_m = 0.04;
constexpr double kOmega_rad_per_s = 2.0 * std::numbers::pi * 0.1;
double Stroke(double t) { return 0.05 + kAmplitude_m * std::sin(kOmega_rad_per_s * t); }
double StrokeVelocity(double t) { return kAmplitude_m * kOmega_rad_per_s * std::cos(kOmega_rad_per_s * t); }

struct Record {
  std::vector<double> t, x;
};

Record SineStroke(const SampledLvdt& lvdt) {
  Record r;
  lvdt.Sample(Stroke, 60.0, &r.t, &r.x);
  return r;
}

// RMS of estimated - true velocity over the samples whose window is not truncated.
double RmsError(const Record& r, const VelocityEstimate& v) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = static_cast<std::size_t>(v.half_window);
       k + static_cast<std::size_t>(v.half_window) < r.t.size(); ++k) {
    const double e = v.velocity_m_per_s[k] - StrokeVelocity(r.t[k]);
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

TEST(PositionNoise, ReadsNoiseAndQuantisationOfAMovingLvdt) {
  const SampledLvdt lvdt;
  const Record r = SineStroke(lvdt);
  // 6000 second differences estimate a variance to about 2 %, sigma to 1 %; the 5 um steps are
  // not exactly white (they correlate with the noise): 5 % allowed.
  constexpr double kNoiseEstimate = 0.05;
  EXPECT_TRUE(IsNearRelative(EstimatePositionNoise(r.x), lvdt.EffectiveNoise(), kNoiseEstimate, "position noise [m]"));
}

TEST(VelocityEstimate, ChoosesTheWindowTheErrorModelPredictsForTheTrueMotion) {
  const SampledLvdt lvdt;
  const Record r = SineStroke(lvdt);
  auto v = EstimateVelocity(r.t, r.x, {});
  ASSERT_TRUE(v.has_value()) << v.error().message;
  // The window the error model picks with the true noise and the true 90th percentile of
  // |v''| = a w^3 |cos| over a period: a w^3 cos(0.05 pi).
  const double true_curvature = kAmplitude_m * std::pow(kOmega_rad_per_s, 3) * std::cos(0.05 * std::numbers::pi);
  const int ideal = BestHalfWindow(lvdt.EffectiveNoise(), true_curvature, 0.01, 1500);
  // The error is flat near its optimum (N^-3/2 against N^2): a window within a factor 1.5 of
  // the ideal one costs under 10 % more error. Both estimates (noise, curvature) come from
  // the data, hence the factor.
  constexpr double kWindowFactor = 1.5;
  EXPECT_GE(v->half_window, ideal / kWindowFactor) << "ideal h = " << ideal;
  EXPECT_LE(v->half_window, ideal * kWindowFactor) << "ideal h = " << ideal;
  EXPECT_TRUE(IsNearRelative(v->curvature_m_per_s3, true_curvature, 0.2, "90th percentile |v''| [m/s^3]"));
  EXPECT_EQ(v->lag_s, 0.0);
  EXPECT_TRUE(v->automatic);
  EXPECT_EQ(v->window_samples(), 2 * v->half_window + 1);
  EXPECT_DOUBLE_EQ(v->window_s(), v->window_samples() * 0.01);
}

TEST(VelocityEstimate, MeasuredErrorMatchesThePredictedError) {
  const SampledLvdt lvdt;
  const Record r = SineStroke(lvdt);
  auto v = EstimateVelocity(r.t, r.x, {});
  ASSERT_TRUE(v.has_value()) << v.error().message;
  const double measured = RmsError(r, *v);
  const double predicted = std::hypot(v->velocity_noise_m_per_s, v->velocity_bias_m_per_s);
  // The prediction's bias term uses the 90th percentile |v''| (0.99 x the peak) where the
  // record's RMS is 0.71 x the peak, so it overstates the bias; the noise model is exact for
  // white noise: 25 % allowed.
  constexpr double kPredictionFactor = 0.25;
  EXPECT_TRUE(IsNearRelative(measured, predicted, kPredictionFactor, "RMS velocity error [m/s]"));
  // The noise alone is a lower bound of the error, not far below it at the optimum.
  EXPECT_LE(v->velocity_noise_m_per_s, measured);
  EXPECT_GE(v->velocity_noise_m_per_s, 0.5 * measured);
  // And the error is small against the motion: under 0.2 % of the peak velocity (25 mm/s).
  EXPECT_LT(measured, 2e-3 * kAmplitude_m * kOmega_rad_per_s);
}

TEST(VelocityEstimate, FixedWindowIsUsedAsGiven) {
  const SampledLvdt lvdt;
  const Record r = SineStroke(lvdt);
  auto v = EstimateVelocity(r.t, r.x, {.window_s = 0.51});
  ASSERT_TRUE(v.has_value()) << v.error().message;
  EXPECT_EQ(v->window_samples(), 51);
  EXPECT_FALSE(v->automatic);
  // Its noise follows the formula with the estimated sigma.
  EXPECT_TRUE(IsNearRelative(v->velocity_noise_m_per_s, SlopeNoise(lvdt.EffectiveNoise(), 0.01, 25), 0.05,
                             "velocity noise [m/s]"));
}

TEST(VelocityEstimate, ExactOnAStraightStrokeWithoutNoise) {
  std::vector<double> t, x;
  for (int k = 0; k < 200; ++k) {
    t.push_back(0.01 * k);
    x.push_back(0.01 + 0.02 * 0.01 * k);
  }
  auto v = EstimateVelocity(t, x, {});
  ASSERT_TRUE(v.has_value()) << v.error().message;
  EXPECT_LT(v->position_noise_m, 1e-15);  // rounding of the sampled line only
  for (const double velocity : v->velocity_m_per_s) {
    EXPECT_TRUE(IsNearRelative(velocity, 0.02, 1e-9, "velocity [m/s]"));
  }
}

TEST(VelocityEstimateBadInput, TimeNotIncreasing) {
  const std::vector<double> t = {0.0, 0.01, 0.02, 0.015, 0.04, 0.05};
  const std::vector<double> x = {0.0, 1e-3, 2e-3, 3e-3, 4e-3, 5e-3};
  auto v = EstimateVelocity(t, x, {});
  ASSERT_FALSE(v.has_value());
  EXPECT_EQ(v.error().kind, VelocityError::Kind::kTimeNotIncreasing);
  EXPECT_EQ(v.error().sample, 3u);
  EXPECT_EQ(v.error().message, "expected increasing time, got t = 0.015 s after t = 0.02 s");
}

// An LVDT at rest toggling between two codes 5 um apart: |d2| = 10 um everywhere, so sigma =
// 10 um / sqrt(6) = 4.082 um, and the 5 um span is well within 10 sigma.
TEST(VelocityEstimateBadInput, FlatPosition) {
  std::vector<double> t, x;
  for (int k = 0; k < 500; ++k) {
    t.push_back(0.01 * k);
    x.push_back(0.03 + 5e-6 * (k % 2));
  }
  auto v = EstimateVelocity(t, x, {});
  ASSERT_FALSE(v.has_value());
  EXPECT_EQ(v.error().kind, VelocityError::Kind::kNoMotion);
  EXPECT_EQ(v.error().message, "expected the position to move, it spans 0.005 mm, within 10 x its noise 0.004082 mm");
}

TEST(VelocityEstimateBadInput, ExactlyConstantPosition) {
  const std::vector<double> t = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  const std::vector<double> x(6, 0.02);
  auto v = EstimateVelocity(t, x, {});
  ASSERT_FALSE(v.has_value());
  EXPECT_EQ(v.error().message, "expected the position to move, it spans 0 mm, within 10 x its noise 0 mm");
}

TEST(VelocityEstimateBadInput, TooFewSamplesForTheWindow) {
  std::vector<double> t, x;
  for (int k = 0; k < 12; ++k) {
    t.push_back(0.02 * k);
    x.push_back(1e-4 * k);
  }
  auto v = EstimateVelocity(t, x, {.window_s = 0.5});
  ASSERT_FALSE(v.has_value());
  EXPECT_EQ(v.error().kind, VelocityError::Kind::kTooFewSamples);
  EXPECT_EQ(v.error().message, "expected at least 25 samples for a 0.5 s velocity window, got 12");
  auto automatic = EstimateVelocity(std::span(t).first(4), std::span(x).first(4), {});
  ASSERT_FALSE(automatic.has_value());
  EXPECT_EQ(automatic.error().message, "expected at least 5 samples for a velocity window, got 4");
}

}  // namespace
}  // namespace valvemap

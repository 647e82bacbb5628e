// Primary stage identification on synthetic recordings with known truth (the thesis's primary
// stage, eqs 2.17 and 2.19), noise and 60 Hz hum with fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "signal/parameter_covariance.h"
#include "stage/lti_simulation.h"
#include "stage/primary_static_fit.h"
#include "stage/primary_step_fit.h"
#include "stage/thesis_parameters.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

// The sysid acceptance: a and b within 2 %, tau within 5 %.
constexpr double kGainLawTolerance = 0.02;
constexpr double kTimeConstantTolerance = 0.05;
// Thesis repeatability (Sec. 2.2.1): pressure spread about 0.034 MPa; 60 Hz hum (Sec. 2.2.2).
constexpr double kPressureNoise_Pa = 0.034e6 / 3.0;
constexpr double kHumAmplitude_Pa = 0.02e6;
constexpr double kSupplies_Pa[] = {3.45e6, 5.17e6, 6.89e6};

const PrimaryStageModel kTruth = ThesisPrimaryStage();

StageRecord Simulate(const std::vector<double>& volts, double ts, double supply, unsigned seed, double hum = 0.0) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, kPressureNoise_Pa);
  StageRecord record;
  record.name = "synthetic-" + std::to_string(seed);
  record.ts_s = ts;
  record.input = volts;
  record.output = SimulateResponse(kTruth.TransferFunctionAt(supply), volts, ts);
  for (std::size_t k = 0; k < volts.size(); ++k) {
    record.output[k] +=
        noise(random) + hum * std::sin(2.0 * std::numbers::pi * 60.0 * static_cast<double>(k) * ts + 0.3);
  }
  record.supply_Pa = supply;
  return record;
}

TEST(PrimaryStepFitTest, RecoversGainLawAndTimeConstantThroughHum) {
  // 0.5, 1.5, 3 V steps (Sec. 2.2.2), 0.1 s records at 10 kHz, at three supply pressures.
  const double ts = 1e-4;
  std::vector<StageRecord> runs;
  unsigned seed = 1;
  for (double supply : kSupplies_Pa) {
    for (double step : {0.5, 1.5, 3.0}) {
      std::vector<double> volts(1000, 0.0);
      std::fill(volts.begin() + 100, volts.end(), step);
      runs.push_back(Simulate(volts, ts, supply, seed++, kHumAmplitude_Pa));
    }
  }
  PrimaryStepOptions options;
  const Expected<PrimaryStepFit> fit = FitPrimaryStep(runs, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_TRUE(fit->fit.summary.IsSolutionUsable()) << fit->fit.summary.BriefReport();
  EXPECT_TRUE(IsNearRelative(fit->model.slope_per_V, kTruth.slope_per_V, kGainLawTolerance, "a [1/V]"));
  EXPECT_TRUE(IsNearRelative(fit->model.offset_Pa_per_V, kTruth.offset_Pa_per_V, kGainLawTolerance, "b [Pa/V]"));
  EXPECT_TRUE(IsNearRelative(fit->model.tau_s, kTruth.tau_s, kTimeConstantTolerance, "tau [s]"));
  ASSERT_EQ(fit->mains.size(), runs.size());
  for (const MainsEstimate& mains : fit->mains) {
    EXPECT_EQ(mains.frequency_Hz, 60.0);
    // The hum amplitude is recovered to within the noise's share of a 0.1 s record.
    EXPECT_TRUE(IsNearRelative(mains.amplitudes[0], kHumAmplitude_Pa, 0.1, "hum amplitude [Pa]"));
  }
}

// Readings of one regulator setting (stage/gain_law.h): 4.48 MPa with the ~0.01 % scatter of
// record means that used to give a law through noise (a = 8.19 /V on the bundled steps).
constexpr double kOneSetting_Pa[] = {4.4796e6, 4.4801e6, 4.4798e6};
// K_p(4.48 MPa) = 1.58e-2 x 4.48e6 + 1.23e5 = 1.9378e5 Pa/V (eq 2.17): three digits in the text,
// 2.8e2 Pa/V from the rounding boundary, four standard errors of the 3 V steps' K_p.
constexpr const char* kNotSeparableSteps =
    "a and b are not separable: every step is at Ps = 4.48 MPa; K_p(4.48 MPa) = 1.94e+05 Pa/V is determined";

TEST(PrimaryStepFitTest, OneSupplySettingFitsKpThereAndSaysAAndBAreNotSeparable) {
  std::vector<StageRecord> runs;
  unsigned seed = 7;
  for (double supply : kOneSetting_Pa) {
    std::vector<double> volts(1000, 0.0);
    std::fill(volts.begin() + 100, volts.end(), 3.0);  // the largest linear step: K_p to ~0.04 %
    runs.push_back(Simulate(volts, 1e-4, supply, seed++));
  }
  for (const bool free_gain : {false, true}) {
    PrimaryStepOptions options;
    options.free_gain = free_gain;
    const Expected<PrimaryStepFit> fit = FitPrimaryStep(runs, options);
    ASSERT_TRUE(fit.has_value()) << fit.error().message;
    const GainLaw& law = fit->gain_law;
    EXPECT_FALSE(law.separable);
    EXPECT_EQ(law.note, kNotSeparableSteps);
    EXPECT_TRUE(IsNearRelative(law.gain_Pa_per_V, kTruth.GainAt(4.48e6), kGainLawTolerance, "K_p [Pa/V]"));
    // The model holds K_p at the tested pressure only: a = 0, b = K_p, supply range that setting.
    EXPECT_EQ(fit->model.slope_per_V, 0.0);
    EXPECT_EQ(fit->model.offset_Pa_per_V, law.gain_Pa_per_V);
    EXPECT_EQ(fit->model.supply_min_Pa, fit->model.supply_max_Pa);
    EXPECT_TRUE(IsNearRelative(fit->model.tau_s, kTruth.tau_s, kTimeConstantTolerance, "tau [s]"));
    // K_p's error from the covariance; the interval is the t quantile times it.
    EXPECT_GT(law.gain_se_Pa_per_V, 0.0);
    EXPECT_TRUE(IsNearRelative(law.gain_half_width_95_Pa_per_V, StudentT975(law.dof) * law.gain_se_Pa_per_V, 1e-12,
                               "95 % half width [Pa/V]"));
  }
}

TEST(PrimaryStaticFitTest, StaircasesGiveTheGainLawAndTheLinearRange) {
  // 0 -> 3.5 V in 0.5 V steps every 5 s (Sec. 2.2.1, extended past the 3 V linear range), 100 Hz.
  const double ts = 0.01;
  std::vector<StageRecord> staircases;
  unsigned seed = 11;
  for (double supply : kSupplies_Pa) {
    std::vector<double> volts;
    for (int level = 0; level <= 7; ++level) volts.insert(volts.end(), 500, 0.5 * level);
    std::vector<double> clamped = volts;
    for (double& v : clamped) v = std::min(v, kTruth.linear_range_V);  // saturation beyond 3 V
    StageRecord record = Simulate(clamped, ts, supply, seed++);
    record.input = volts;
    staircases.push_back(record);
  }
  // A slow triangle ramp with backlash (play) of 0.05 V half-width on the command.
  const double play = 0.05;
  std::vector<double> ramp_volts, played;
  double held = -2.5 + play;
  const int half = 8000;  // 200 s per branch at 40 Hz
  for (int k = 0; k <= 2 * half; ++k) {
    const double v = k <= half ? -2.5 + 5.0 * k / half : 2.5 - 5.0 * (k - half) / half;
    held = std::clamp(held, v - play, v + play);
    ramp_volts.push_back(v);
    played.push_back(held);
  }
  StageRecord ramp = Simulate(played, 0.025, 5.17e6, 99);
  ramp.input = ramp_volts;

  const Expected<PrimaryStaticFit> fit = FitPrimaryStatic(staircases, {ramp});
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_TRUE(IsNearRelative(fit->gain_law.slope_per_V, kTruth.slope_per_V, kGainLawTolerance, "a [1/V]"));
  EXPECT_TRUE(IsNearRelative(fit->gain_law.offset_Pa_per_V, kTruth.offset_Pa_per_V, kGainLawTolerance, "b [Pa/V]"));
  EXPECT_GT(fit->gain_law.r_squared, 0.999);
  EXPECT_TRUE(IsNearAbsolute(fit->model.linear_range_V, kTruth.linear_range_V, 1e-9, "linear range [V]"));
  for (const StaticRun& run : fit->runs) EXPECT_TRUE(run.saturation_seen) << run.name;
  // Loop width 2 x play on a span of 5 V - 2 x play of command: 2.04 %. The noise on a bin-mean
  // difference (800 samples a branch and bin) is 0.057 % of the span: 3 sigma is 0.17 points.
  constexpr double kHysteresisTolerance_pct = 0.2;
  ASSERT_TRUE(fit->hysteresis_pct.has_value());
  EXPECT_TRUE(IsNearAbsolute(*fit->hysteresis_pct, 100.0 * 2.0 * play / (5.0 - 2.0 * play), kHysteresisTolerance_pct,
                             "hysteresis [%]"));
}

TEST(PrimaryStaticFitTest, OneSupplySettingGivesKpThereNotALaw) {
  std::vector<double> volts;
  for (int level = 0; level <= 5; ++level) volts.insert(volts.end(), 200, 0.5 * level);
  const Expected<PrimaryStaticFit> fit =
      FitPrimaryStatic({Simulate(volts, 0.01, kOneSetting_Pa[0], 3), Simulate(volts, 0.01, kOneSetting_Pa[1], 4)}, {});
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_FALSE(fit->gain_law.separable);
  EXPECT_EQ(
      fit->gain_law.note,
      "a and b are not separable: every staircase is at Ps = 4.48 MPa; K_p(4.48 MPa) = 1.94e+05 Pa/V is determined");
  EXPECT_TRUE(IsNearRelative(fit->gain_law.gain_Pa_per_V, kTruth.GainAt(4.48e6), kGainLawTolerance, "K_p [Pa/V]"));
  EXPECT_EQ(fit->gain_law.dof, 1.0);  // two staircases: their scatter, n - 1
}

}  // namespace
}  // namespace valvemap

// Standard errors and 95 % intervals of the primary stage's gain law K_p = a Ps + b and lag tau
// (eqs 2.17, 2.19) against Monte Carlo truth: 200 seeded noise realisations of small step
// records at three supply pressures, each fitted; the spread of the estimates must match the
// mean reported standard error and the intervals must cover the truth at their nominal rate.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <span>

#include "monte_carlo.h"
#include "signal/parameter_covariance.h"
#include "stage/lti_simulation.h"
#include "stage/primary_step_fit.h"
#include "stage/thesis_parameters.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::CoverageRow;
using testing::ExpectCalibrated;
using testing::IsNearRelative;

const PrimaryStageModel kTruth = ThesisPrimaryStage();
constexpr double kSupplies_Pa[] = {3.45e6, 5.17e6, 6.89e6};  // the thesis's settings (Sec. 2.2.1)
// Thesis repeatability (Sec. 2.2.1): pressure spread about 0.034 MPa.
constexpr double kPressureNoise_Pa = 0.034e6 / 3.0;
constexpr int kRealisations = testing::kMonteCarloRealisations;
// Small records: a 2 V step at 5 ms into 100 ms at 4 kHz (400 samples, 19 time constants).
constexpr double kSamplePeriod_s = 2.5e-4;
constexpr std::size_t kSamples = 400;
constexpr std::size_t kStepSample = 20;
constexpr double kStep_V = 2.0;
constexpr double kSettleTolerance = 0.2;

// Noise: white Gaussian, or AR(1) e_k = rho e_{k-1} + w_k with the same marginal sd.
std::vector<StageRecord> Records(std::mt19937& random, double ar_coefficient,
                                 std::span<const double> supplies = kSupplies_Pa) {
  std::vector<StageRecord> records;
  for (double supply : supplies) {
    StageRecord record;
    record.name = "mc";
    record.ts_s = kSamplePeriod_s;
    record.input.assign(kSamples, 0.0);
    std::fill(record.input.begin() + kStepSample, record.input.end(), kStep_V);
    record.output = SimulateResponse(kTruth.TransferFunctionAt(supply), record.input, kSamplePeriod_s);
    testing::AddAr1Noise(record.output, kPressureNoise_Pa, ar_coefficient, random);
    record.supply_Pa = supply;
    records.push_back(std::move(record));
  }
  return records;
}

// Fits over kRealisations: rows a, b, tau (the gain law fitted directly, or through free
// per-run gains); with `one_setting`, every record at 4.48 MPa and rows K_p there, tau.
std::vector<CoverageRow> MonteCarlo(unsigned seed, double ar_coefficient, bool free_gain, bool one_setting = false) {
  constexpr double kOneSetting_Pa[] = {4.48e6, 4.48e6, 4.48e6};
  std::vector<CoverageRow> rows{{"a [1/V]", kTruth.slope_per_V, {}, {}, 0},
                                {"b [Pa/V]", kTruth.offset_Pa_per_V, {}, {}, 0},
                                {"tau [s]", kTruth.tau_s, {}, {}, 0}};
  if (one_setting) rows = {{"K_p(4.48 MPa) [Pa/V]", kTruth.GainAt(4.48e6), {}, {}, 0}, rows[2]};
  std::mt19937 random(seed);
  PrimaryStepOptions options;
  options.remove_mains = false;  // white or AR noise, no hum: the covariance alone is tested
  options.free_gain = free_gain;
  // The records settle by construction (19 time constants); the drift check, meant for rig
  // records, would reject realisations whose short settle window the noise tilts.
  options.features.settle_tolerance = kSettleTolerance;
  double inflation = 0.0;
  for (int k = 0; k < kRealisations; ++k) {
    const Expected<PrimaryStepFit> fit = FitPrimaryStep(
        one_setting ? Records(random, ar_coefficient, kOneSetting_Pa) : Records(random, ar_coefficient), options);
    EXPECT_TRUE(fit.has_value() && fit->fit.summary.IsSolutionUsable() && fit->fit.uncertainty &&
                fit->gain_law.separable != one_setting)
        << (fit ? fit->fit.summary.BriefReport() : fit.error().message);
    if (!fit || !fit->fit.uncertainty) continue;
    const GainLaw& law = fit->gain_law;
    const std::size_t tau = fit->parameter_names.size() - 1;
    if (one_setting) {
      rows[0].Add(law.gain_Pa_per_V, law.gain_se_Pa_per_V, law.gain_half_width_95_Pa_per_V);
    } else {
      rows[0].Add(law.slope_per_V, law.slope_se_per_V, law.slope_half_width_95_per_V);
      rows[1].Add(law.offset_Pa_per_V, law.offset_se_Pa_per_V, law.offset_half_width_95_Pa_per_V);
    }
    rows.back().Add(fit->model.tau_s, fit->fit.uncertainty->standard_errors[tau],
                    fit->fit.uncertainty->half_width_95[tau]);
    inflation += fit->fit.uncertainty->variance_inflation / kRealisations;
  }
  std::cout << "mean variance inflation " << inflation << "\n";
  return rows;
}

TEST(GainLawUncertaintyTest, WhiteNoiseGainLawFit) {
  ExpectCalibrated(MonteCarlo(2026, 0.0, false), "gain law, white");
}

TEST(GainLawUncertaintyTest, WhiteNoiseLawThroughFreeGains) {
  ExpectCalibrated(MonteCarlo(2027, 0.0, true), "free gains, white");
}

TEST(GainLawUncertaintyTest, WhiteNoiseOneSettingGain) {
  ExpectCalibrated(MonteCarlo(2029, 0.0, false, true), "one setting, white");
}

// AR(1) noise with rho = 0.6: uncorrected, the errors would be sqrt((1 + rho) / (1 - rho)) = 2
// times too small; the effective-sample-size inflation restores them.
TEST(GainLawUncertaintyTest, CorrelatedNoiseIsCorrectedByTheEffectiveSampleSize) {
  ExpectCalibrated(MonteCarlo(2028, 0.6, false), "gain law, AR(1) 0.6");
}

// One realisation of longer records: a and b recovered within 3 of their reported standard
// errors and within the 2 % of the simulated-rig acceptance (docs/sysid.md: a, b within 2 %).
TEST(GainLawUncertaintyTest, MultiPressureStepsRecoverAAndB) {
  std::mt19937 random(99);
  std::vector<StageRecord> records = Records(random, 0.0);
  PrimaryStepOptions options;
  options.remove_mains = false;
  const Expected<PrimaryStepFit> fit = FitPrimaryStep(records, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  const GainLaw& law = fit->gain_law;
  ASSERT_TRUE(law.separable);
  constexpr double kGainLawTolerance = 0.02;
  constexpr double kStandardErrors = 3.0;
  EXPECT_TRUE(IsNearRelative(law.slope_per_V, kTruth.slope_per_V, kGainLawTolerance, "a [1/V]"));
  EXPECT_TRUE(IsNearRelative(law.offset_Pa_per_V, kTruth.offset_Pa_per_V, kGainLawTolerance, "b [Pa/V]"));
  EXPECT_LE(std::abs(law.slope_per_V - kTruth.slope_per_V), kStandardErrors * law.slope_se_per_V);
  EXPECT_LE(std::abs(law.offset_Pa_per_V - kTruth.offset_Pa_per_V), kStandardErrors * law.offset_se_Pa_per_V);
  // The degrees of freedom: 3 x 400 samples less a, b, tau.
  EXPECT_EQ(law.dof, 3.0 * kSamples - 3.0);
}

}  // namespace
}  // namespace valvemap

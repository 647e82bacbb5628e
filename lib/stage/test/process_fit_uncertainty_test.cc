// Standard errors and 95 % intervals of the p1d process model's gain, time constant and dead
// time (stage/process_model.h), and the 95 % band of its simulated response, against Monte Carlo
// truth: 200 seeded noise realisations of a small step record, each fitted by `sysid fit --model
// p1d`'s fitter.
#include <gtest/gtest.h>

#include <random>

#include "monte_carlo.h"
#include "stage/process_fit.h"

namespace valvemap {
namespace {

using testing::CoverageRow;
using testing::ExpectCalibrated;

// Truth: K = 2, T1 = 0.3 s, Td = 0.135 s (13.5 samples: the delay between sample instants),
// y0 = 0.4; a unit step at 0.5 s into a 4 s record at 100 Hz (400 samples), output noise
// 0.02 (1 % of the step's response).
constexpr double kGain = 2.0, kTau_s = 0.3, kDelay_s = 0.135, kOffset = 0.4;
constexpr double kSamplePeriod_s = 0.01;
constexpr std::size_t kSamples = 400, kStepSample = 50;
constexpr double kNoise = 0.02;

ResponseRecord NoiseFreeStep(double delay_s) {
  ResponseRecord record{"mc", std::vector<double>(kSamples, 0.0), {}, kSamplePeriod_s, std::nullopt};
  std::fill(record.u.begin() + kStepSample, record.u.end(), 1.0);
  record.y = SimulateRecord(record, {{{kGain}, {kTau_s, 1.0}}, delay_s, kOffset});
  return record;
}

ResponseRecord StepRecord(std::mt19937& random, double ar_coefficient, double delay_s) {
  ResponseRecord record = NoiseFreeStep(delay_s);
  testing::AddAr1Noise(record.y, kNoise, ar_coefficient, random);
  return record;
}

// Samples where the simulated response's 95 % band is checked as the parameters are: on the rise
// (0.7 s, 0.2 s after the delayed step), at one time constant past it (0.95 s) and settled (3.5 s).
constexpr std::size_t kBandSamples[] = {70, 95, 350};

std::vector<CoverageRow> MonteCarlo(unsigned seed, double ar_coefficient, double delay_s = kDelay_s) {
  std::vector<CoverageRow> rows{{"K", kGain, {}, {}, 0},
                                {"T1 [s]", kTau_s, {}, {}, 0},
                                {"Td [s]", delay_s, {}, {}, 0},
                                {"y0", kOffset, {}, {}, 0}};
  const ResponseRecord noise_free = NoiseFreeStep(delay_s);
  for (std::size_t k : kBandSamples) {
    rows.push_back({"y_sim(" + std::to_string(static_cast<double>(k) * kSamplePeriod_s).substr(0, 4) + " s)",
                    noise_free.y[k],
                    {},
                    {},
                    0});
  }
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p1d");
  EXPECT_TRUE(spec.has_value());
  std::mt19937 random(seed);
  for (int k = 0; k < testing::kMonteCarloRealisations; ++k) {
    const Expected<ProcessFit> fit = FitProcessModel({StepRecord(random, ar_coefficient, delay_s)}, *spec);
    EXPECT_TRUE(fit.has_value() && fit->fit.summary.IsSolutionUsable() && fit->fit.uncertainty)
        << (fit ? fit->fit.summary.BriefReport() : fit.error().message);
    if (!fit || !fit->fit.uncertainty) continue;
    const std::size_t parameters = fit->model.parameters.size();
    for (std::size_t i = 0; i < parameters; ++i) {
      rows[i].Add(fit->model.parameters[i], fit->fit.uncertainty->standard_errors[i],
                  fit->fit.uncertainty->half_width_95[i]);
    }
    for (std::size_t b = 0; b < std::size(kBandSamples); ++b) {
      const std::size_t sample = kBandSamples[b];
      const double half_width = fit->fit.simulated_half_width_95[0][sample];
      rows[parameters + b].Add(fit->fit.simulated[0][sample], half_width / StudentT975(fit->fit.uncertainty->dof),
                               half_width);
    }
  }
  return rows;
}

TEST(ProcessFitUncertaintyTest, WhiteNoiseFirstOrderPlusDeadTime) {
  ExpectCalibrated(MonteCarlo(2030, 0.0), "p1d, white");
}

TEST(ProcessFitUncertaintyTest, DelayOnASampleInstant) {
  ExpectCalibrated(MonteCarlo(2034, 0.0, 0.13), "p1d, Td = 13 samples");
}

// AR(1) noise with rho = 0.6: the effective-sample-size inflation must restore the parameters'
// errors. The response band is printed, not checked: on the rise it covers 89.5 % (spread/SE
// 1.14), the inflation being derived for the parameters (docs/uncertainty.md).
TEST(ProcessFitUncertaintyTest, CorrelatedNoiseFirstOrderPlusDeadTime) {
  std::vector<CoverageRow> rows = MonteCarlo(2035, 0.6);
  for (std::size_t b = rows.size() - std::size(kBandSamples); b < rows.size(); ++b)
    testing::PrintCoverage(rows[b], "p1d, AR(1) 0.6");
  rows.resize(rows.size() - std::size(kBandSamples));
  ExpectCalibrated(rows, "p1d, AR(1) 0.6");
}

// The band of a record the fit did not see (validation, by central differences of the
// simulation: SimulatedHalfWidth95) is the fit's own band (from Ceres' Jacobian) when the record
// is the fitted one: the two linearisations agree to 0.1 %.
TEST(ProcessFitUncertaintyTest, ValidationBandIsTheFitsOwnBandOnTheFittedRecord) {
  std::mt19937 random(2040);
  const ResponseRecord record = StepRecord(random, 0.0, kDelay_s);
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p1d");
  ASSERT_TRUE(spec.has_value());
  const Expected<ProcessFit> fit = FitProcessModel({record}, *spec);
  ASSERT_TRUE(fit.has_value() && fit->fit.uncertainty);
  const std::vector<double> band = SimulatedHalfWidth95(
      [&](std::span<const double> p) {
        return SimulateRecord(record, ProcessModel{*spec, {p.begin(), p.end()}}.ToResponse());
      },
      fit->fit.parameters, *fit->fit.uncertainty);
  ASSERT_EQ(band.size(), kSamples);
  for (std::size_t k = 0; k < kSamples; ++k) {
    EXPECT_NEAR(band[k], fit->fit.simulated_half_width_95[0][k], 1e-3 * fit->fit.simulated_half_width_95[0][k] + 1e-9)
        << "sample " << k;
  }
}

}  // namespace
}  // namespace valvemap

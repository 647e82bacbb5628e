// Standard errors and 95 % intervals of the p1d process model's gain, time constant and dead
// time (stage/process_model.h) against Monte Carlo truth: 200 seeded noise realisations of a
// small step record, each fitted by `sysid fit --model p1d`'s fitter.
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

ResponseRecord StepRecord(std::mt19937& random, double ar_coefficient, double delay_s) {
  ResponseRecord record{"mc", std::vector<double>(kSamples, 0.0), {}, kSamplePeriod_s, std::nullopt};
  std::fill(record.u.begin() + kStepSample, record.u.end(), 1.0);
  record.y = SimulateRecord(record, {{{kGain}, {kTau_s, 1.0}}, delay_s, kOffset});
  std::normal_distribution<double> white(0.0, kNoise * std::sqrt(1.0 - ar_coefficient * ar_coefficient));
  double e = std::normal_distribution<double>(0.0, kNoise)(random);
  for (double& y : record.y) {
    y += e;
    e = ar_coefficient * e + white(random);
  }
  return record;
}

std::vector<CoverageRow> MonteCarlo(unsigned seed, double ar_coefficient, double delay_s = kDelay_s) {
  std::vector<CoverageRow> rows{{"K", kGain, {}, {}, 0},
                                {"T1 [s]", kTau_s, {}, {}, 0},
                                {"Td [s]", delay_s, {}, {}, 0},
                                {"y0", kOffset, {}, {}, 0}};
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p1d");
  EXPECT_TRUE(spec.has_value());
  std::mt19937 random(seed);
  for (int k = 0; k < testing::kMonteCarloRealisations; ++k) {
    const Expected<ProcessFit> fit = FitProcessModel({StepRecord(random, ar_coefficient, delay_s)}, *spec);
    EXPECT_TRUE(fit.has_value() && fit->fit.converged && fit->fit.uncertainty) << (fit ? fit->fit.report : fit.error().message);
    if (!fit || !fit->fit.uncertainty) continue;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].Add(fit->model.parameters[i], fit->fit.uncertainty->standard_errors[i], fit->fit.uncertainty->half_width_95[i]);
    }
  }
  return rows;
}

TEST(ProcessFitUncertaintyTest, WhiteNoiseFirstOrderPlusDeadTime) { ExpectCalibrated(MonteCarlo(2030, 0.0), "p1d, white"); }

TEST(ProcessFitUncertaintyTest, DelayOnASampleInstant) { ExpectCalibrated(MonteCarlo(2034, 0.0, 0.13), "p1d, Td = 13 samples"); }

// AR(1) noise with rho = 0.6: the effective-sample-size inflation must restore the errors.
TEST(ProcessFitUncertaintyTest, CorrelatedNoiseFirstOrderPlusDeadTime) { ExpectCalibrated(MonteCarlo(2035, 0.6), "p1d, AR(1) 0.6"); }

}  // namespace
}  // namespace valvemap

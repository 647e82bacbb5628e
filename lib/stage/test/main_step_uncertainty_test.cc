// Standard error and 95 % interval of the main stage's damping beta (eq 2.34, m and k held as
// the thesis measures them, Sec. 2.2.3) against Monte Carlo truth: 200 seeded LVDT-noise
// realisations of a small measured-pressure step record, each fitted.
#include <gtest/gtest.h>

#include <random>

#include "monte_carlo.h"
#include "stage/lti_simulation.h"
#include "stage/main_step_fit.h"
#include "stage/thesis_parameters.h"

namespace valvemap {
namespace {

using testing::CoverageRow;
using testing::ExpectCalibrated;

const MainStageModel kTruth = ThesisMainStage();
// Small records: a 30 kPa activation-pressure step at 1 s into 30 s at 20 Hz (600 samples, six
// of the dominant time constant beta / k = 4.9 s); LVDT noise 2 um (Sec. 2.2.3's sensor).
constexpr double kSamplePeriod_s = 0.05;
constexpr std::size_t kSamples = 600, kStepSample = 20;
constexpr double kStep_Pa = 3e4;
constexpr double kLvdtNoise_m = 2e-6;

StageRecord StepRecord(std::mt19937& random, double ar_coefficient) {
  StageRecord record;
  record.name = "mc";
  record.ts_s = kSamplePeriod_s;
  record.input.assign(kSamples, 0.0);
  std::fill(record.input.begin() + kStepSample, record.input.end(), kStep_Pa);
  record.output = SimulateResponse(kTruth.PositionFromPressure(), record.input, kSamplePeriod_s);
  testing::AddAr1Noise(record.output, kLvdtNoise_m, ar_coefficient, random);
  return record;
}

std::vector<CoverageRow> MonteCarlo(unsigned seed, double ar_coefficient) {
  std::vector<CoverageRow> rows{{"beta [N s/m]", kTruth.beta_Ns_per_m, {}, {}, 0}};
  MainStepOptions options;
  options.fixed = {{"m_kg", thesis::kSpoolMass_kg}, {"k_N_per_m", thesis::kSpringRate_N_per_m}};
  options.pilot_area_m2 = thesis::kPilotArea_m2;
  std::mt19937 random(seed);
  for (int k = 0; k < testing::kMonteCarloRealisations; ++k) {
    const Expected<MainStepFit> fit = FitMainStep({StepRecord(random, ar_coefficient)}, options);
    EXPECT_TRUE(fit.has_value() && fit->fit.summary.IsSolutionUsable() && fit->fit.uncertainty)
        << (fit ? fit->fit.summary.BriefReport() : fit.error().message);
    if (!fit || !fit->fit.uncertainty) continue;
    constexpr std::size_t kBeta = 1;  // m_kg, beta_Ns_per_m, k_N_per_m
    rows[0].Add(fit->model.beta_Ns_per_m, fit->fit.uncertainty->standard_errors[kBeta],
                fit->fit.uncertainty->half_width_95[kBeta]);
  }
  return rows;
}

TEST(MainStepUncertaintyTest, WhiteLvdtNoiseDamping) { ExpectCalibrated(MonteCarlo(2031, 0.0), "main beta, white"); }

// AR(1) noise with rho = 0.6: the effective-sample-size inflation must restore the errors.
TEST(MainStepUncertaintyTest, CorrelatedNoiseDamping) {
  ExpectCalibrated(MonteCarlo(2032, 0.6), "main beta, AR(1) 0.6");
}

}  // namespace
}  // namespace valvemap

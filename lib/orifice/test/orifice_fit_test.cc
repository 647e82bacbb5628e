#include "orifice/orifice_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "orifice/test/synthetic_flow.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::MakeSyntheticSamples;
using testing::SyntheticFlowOptions;

// RMS relative error of `model` against the noise-free truth on a 25 x 25 grid over the data
// domain (issue 4: "predicts the noise-free flow over the data domain").
double RmsRelativeErrorOverDomain(const ModifiedOrifice& model, const std::array<double, 6>& truth) {
  constexpr int kGrid = 25;
  const OrificeDomain& d = model.domain;
  double sum = 0.0;
  for (int i = 0; i < kGrid; ++i) {
    for (int k = 0; k < kGrid; ++k) {
      const double x = d.x_min_m + (d.x_max_m - d.x_min_m) * i / (kGrid - 1);
      const double dp = d.dp_min_Pa + (d.dp_max_Pa - d.dp_min_Pa) * k / (kGrid - 1);
      const double q_true = ModifiedOrificeFlow(truth, x, dp);
      const double e = model.Flow(x, dp) / q_true - 1.0;
      sum += e * e;
    }
  }
  return std::sqrt(sum / (kGrid * kGrid));
}

// Issue 4, first "Done when": within 1 % RMS relative of the noise-free law.
constexpr double kDomainRmsTolerance = 0.01;

TEST(OrificeFitTest, RecoversTheSixCoefficientLawFromEveryStart) {
  const SyntheticFlowOptions truth;
  const FlowPoints points = MakeSyntheticSamples(truth, 20000);
  OrificeFitOptions options;
  options.loss = RobustLoss::kHuber;  // the data have meter spikes
  // A user start: the thesis curve-fit coefficients (eqs 3.6-3.7).
  options.user_start = thesis::kCurveFitCoefficients;
  const auto fit = FitModifiedOrifice(points, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_EQ(fit->status, FitStatus::kConverged) << fit->message;
  ASSERT_EQ(fit->starts.size(), 3u);
  for (const FitStart& start : fit->starts) {
    ASSERT_TRUE(start.available) << start.name << ": " << start.note;
    ModifiedOrifice model = fit->model;
    model.c = start.refined_c;
    const double rms = RmsRelativeErrorOverDomain(model, truth.truth);
    EXPECT_LT(rms, kDomainRmsTolerance) << start.name;
    EXPECT_EQ(start.ceres_termination, "CONVERGENCE") << start.name;
  }
  // The classical orifice cannot follow the exponential terms: its error is larger.
  EXPECT_GT(fit->turbulent.mean_rsre_pct, fit->fit.mean_rsre_pct);
  // The band and the standard errors exist and are finite.
  ASSERT_TRUE(fit->covariance.has_value());
  for (double se : fit->standard_error) EXPECT_TRUE(std::isfinite(se) && se > 0.0);
  EXPECT_EQ(fit->band.size(), 81u);
}

TEST(OrificeFitTest, IsDeterministic) {
  const SyntheticFlowOptions truth;
  const FlowPoints points = MakeSyntheticSamples(truth, 5000);
  const OrificeFitOptions options;
  const auto a = FitModifiedOrifice(points, options);
  const auto b = FitModifiedOrifice(points, options);
  ASSERT_TRUE(a && b);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a->model.c[i], b->model.c[i]) << "C" << i + 1;
}

TEST(OrificeFitTest, OneSpoolPositionIsReportedUnidentifiable) {
  SyntheticFlowOptions truth;
  truth.x_m = {1.2e-4};
  truth.spike_probability = 0.0;
  const FlowPoints points = MakeSyntheticSamples(truth, 900);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->status, FitStatus::kUnidentifiable);
  EXPECT_LT(fit->identifiability.reciprocal_condition, 1e-7);
  EXPECT_FALSE(fit->covariance.has_value());
  EXPECT_NE(fit->message.find("1 spool position(s)"), std::string::npos) << fit->message;
}

TEST(OrificeFitTest, NegligibleExponentialTermsAreReportedUnidentifiable) {
  // Exponential amplitudes 1e-12 of the constant terms over the recorded range.
  SyntheticFlowOptions truth;
  truth.truth = {2.0661e-11, 2.0661e-23, -11598.0, 6.313e-4, 6.313e-16, -12785.0};
  truth.spike_probability = 0.0;
  const FlowPoints points = MakeSyntheticSamples(truth, 2000);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->status, FitStatus::kUnidentifiable) << fit->message;
  EXPECT_NE(fit->identifiability.unidentifiable.find("C3"), std::string::npos)
      << fit->identifiability.unidentifiable;
}

TEST(OrificeFitTest, TooFewPointsIsBadInput) {
  FlowPoints points;
  for (int i = 0; i < 5; ++i) points.Add(1e-4 * (i + 1), 1e6, 1e-4, 0.0, 1);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().message, "expected at least 7 operating points for six coefficients, got 5");
}

}  // namespace
}  // namespace valvemap

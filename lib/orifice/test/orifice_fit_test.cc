#include "orifice/orifice_fit.h"

#include <ceres/jet.h>
#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "log/csv_reader.h"
#include "orifice/scaled_orifice_problem.h"
#include "orifice/test/synthetic_flow.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::MakeSyntheticSamples;
using testing::SyntheticFlowOptions;

// RMS relative error of `model` against the noise-free truth on a 25 x 25 grid over the data
// domain (the map-fit acceptance: "predicts the noise-free flow over the data domain").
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

// The map-fit acceptance figure: within 1 % RMS relative of the noise-free law.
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
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  // Levenberg-Marquardt from the simplex's optimum: the cost (squared scaled residuals) moves
  // below the report's two digits.
  EXPECT_EQ(fit->summary.BriefReport(), "converged after 5 iterations, cost 4.4e+00 -> 4.4e+00");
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

TEST(OrificeFitTest, RecoversTheLawFromSteadyWindowsOfARecording) {
  // The rig procedure: each grid point held 4 s at 50 Hz, 1.5 % noise and meter spikes.
  const SyntheticFlowOptions truth;
  const std::string csv = testing::MakeSyntheticRecording(truth, 4.0, 50.0);
  std::vector<std::string> warnings;
  const auto recording = ParseRecording(csv, "synthetic.csv", ReadOptions{}, &warnings);
  ASSERT_TRUE(recording.has_value()) << recording.error().message;
  FlowPoints points;
  const auto source = AppendFlowPoints(*recording, FlowPointOptions{}, &points, &warnings);
  ASSERT_TRUE(source.has_value()) << source.error().message;
  EXPECT_EQ(source->windows, truth.x_m.size() * truth.dp_Pa.size());  // every hold found
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_TRUE(fit->spread_weights);
  for (const FitStart& start : fit->starts) {
    if (!start.available) continue;
    ModifiedOrifice model = fit->model;
    model.c = start.refined_c;
    EXPECT_LT(RmsRelativeErrorOverDomain(model, truth.truth), kDomainRmsTolerance) << start.name;
  }
}

// The fused pass's analytic Jacobian against automatic differentiation of eq 3.8 as written
// once in modified_orifice.h (STYLE.md: every analytic Jacobian checked).
TEST(ScaledOrificeProblemTest, AnalyticNormalEquationsMatchAutodiff) {
  const std::vector<double> x = {0.05e-3, 0.1e-3, 0.2e-3, 0.28e-3, 0.15e-3};
  const std::vector<double> dp = {1e6, 5e6, 2e6, 6.9e6, 3e6};
  const std::vector<double> q = {1e-4, 4e-4, 3e-4, 7e-4, 2.5e-4};
  const std::vector<double> w = {1.0, 0.5, 2.0, 1.0, 1.5};
  const OrificeScales scales{0.28e-3, 6.9e6, 7e-4};
  const ScaledOrificeProblem problem(x, dp, q, w, Weighting::kRelative, scales);
  const auto p = scales.ScaledFromSi(thesis::kOptimizedCoefficients);
  const NormalEquations sums = problem.Evaluate(p, nullptr);
  using Jet = ceres::Jet<double, 6>;
  std::array<Jet, 6> pj;
  for (int i = 0; i < 6; ++i) pj[i] = Jet(p[i], i);
  Matrix6 jtj = Matrix6::Zero();
  Vector6 jtr = Vector6::Zero();
  for (std::size_t n = 0; n < x.size(); ++n) {
    const double q_scaled = q[n] / scales.q_m3_per_s;
    const Jet r = (w[n] / q_scaled) * ModifiedOrificeFlow(pj, x[n] / scales.x_m, dp[n] / scales.dp_Pa) - w[n];
    jtj += r.v * r.v.transpose();
    jtr += r.v * r.a;
  }
  // Same sums in a different order: agreement to a few round-offs.
  constexpr double kRoundOff = 1e-12;
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(testing::IsNearRelative(sums.jtr[i], jtr[i], kRoundOff, "J^T r"));
    for (int k = 0; k < 6; ++k) {
      EXPECT_TRUE(testing::IsNearRelative(sums.jtj(i, k), jtj(i, k), kRoundOff, "J^T J"));
    }
  }
}

// The squared-loss pass works on sums per spool reading (sufficient statistics); it must give
// the normal equations and cost of the point-by-point pass (the robust-loss path, here with
// the trivial loss rho(s) = s), also where readings repeat out of order (a cycled grid) and
// past the 65536 readings that are looked up (the rest merged as consecutive runs only).
TEST(ScaledOrificeProblemTest, SumsPerSpoolReadingEqualThePointByPointPass) {
  SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;
  FlowPoints points;
  constexpr int kDistinct = 70000;  // above the looked-up readings
  for (int i = 0; i < kDistinct; ++i) {
    const double x = 0.02e-3 + 0.26e-3 * i / kDistinct;
    const double dp = truth.dp_Pa[static_cast<std::size_t>(i) % truth.dp_Pa.size()];
    points.AddSample(x, dp, 1.1 * ModifiedOrificeFlow(truth.truth, x, dp));  // 10 % off the law
  }
  const FlowPoints grid = MakeSyntheticSamples(truth, 30000);  // 14 readings, cycled
  for (std::size_t i = 0; i < grid.size(); ++i) {
    points.AddSample(grid.x_m[i], grid.dp_Pa[i], grid.q_m3_per_s[i]);
  }
  const std::vector<double> w(points.size(), 1.0);
  const OrificeScales scales{0.28e-3, 6.9e6, 7e-4};
  const ScaledOrificeProblem problem(points.x_m, points.dp_Pa, points.q_m3_per_s, w, Weighting::kRelative, scales);
  EXPECT_LT(problem.spool_readings(), points.size());  // the grid's repeats were merged
  // The first 65536 points are distinct readings, each looked up; past them one entry per run
  // of equal consecutive readings.
  constexpr std::size_t kLookedUp = 65536;
  std::size_t runs = 0;
  for (std::size_t i = kLookedUp; i < points.size(); ++i) runs += points.x_m[i] != points.x_m[i - 1];
  EXPECT_EQ(problem.spool_readings(), kLookedUp + runs);
  const auto p = scales.ScaledFromSi(thesis::kOptimizedCoefficients);
  const ceres::TrivialLoss trivial;
  const NormalEquations merged = problem.Evaluate(p, nullptr);
  const NormalEquations by_point = problem.Evaluate(p, &trivial);
  // 1e5 terms summed in two orders: a few hundred round-offs of the largest term at most.
  constexpr double kSumOrder = 1e-11;
  EXPECT_TRUE(testing::IsNearRelative(merged.cost, by_point.cost, kSumOrder, "cost"));
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(testing::IsNearRelative(merged.jtr[i], by_point.jtr[i], kSumOrder, "J^T r"));
    for (int k = 0; k < 6; ++k) {
      EXPECT_TRUE(testing::IsNearRelative(merged.jtj(i, k), by_point.jtj(i, k), kSumOrder, "J^T J"));
    }
  }
  // The projection's cost is the sum of squared residuals at the parameters it returns.
  double projected_cost = 0.0;
  const auto projected = problem.ProjectLinear(p[2], p[5], &projected_cost);
  double residual_squares = 0.0;
  for (double r : problem.Residuals(projected)) residual_squares += r * r;
  // The closed form t't - 2 b'h + b'Hb cancels: relative to t't (= N here), round-off.
  constexpr double kClosedFormCancellation = 1e-9;
  EXPECT_NEAR(projected_cost, residual_squares, kClosedFormCancellation * static_cast<double>(points.size()));
}

// Binning x for the simplex merges nothing that was distinct on a grid: with far more bins
// than readings each bin holds one reading, at which its sums are taken, so the binned pass
// is the exact one.
TEST(ScaledOrificeProblemTest, BinnedPassOnAGridIsTheExactPass) {
  SyntheticFlowOptions truth;
  const FlowPoints points = MakeSyntheticSamples(truth, 5000);  // 14 readings
  const std::vector<double> w(points.size(), 1.0);
  const OrificeScales scales{0.28e-3, 6.9e6, 7e-4};
  const ScaledOrificeProblem exact(points.x_m, points.dp_Pa, points.q_m3_per_s, w, Weighting::kRelative, scales);
  const ScaledOrificeProblem binned =
      ScaledOrificeProblem::Binned(points.x_m, points.dp_Pa, points.q_m3_per_s, w, Weighting::kRelative, scales, 4096);
  const auto p = scales.ScaledFromSi(thesis::kOptimizedCoefficients);
  const NormalEquations a = exact.Evaluate(p, nullptr), b = binned.Evaluate(p, nullptr);
  // A bin's mean of equal readings is the reading to a round-off; sums in another order.
  constexpr double kSumOrder = 1e-11;
  EXPECT_TRUE(testing::IsNearRelative(b.cost, a.cost, kSumOrder, "cost"));
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(testing::IsNearRelative(b.jtj(i, i), a.jtj(i, i), kSumOrder, "J^T J"));
    // J^T r cancels: relative to sum |j r| <= sqrt(cost (J^T J)_ii) (Cauchy-Schwarz).
    EXPECT_NEAR(b.jtr[i], a.jtr[i], kSumOrder * std::sqrt(a.cost * a.jtj(i, i)));
  }
}

// A spool that moves sample to sample (every x distinct): the simplex runs on x binned into
// simplex_points bins, Ceres on the exact points. The optimum is the one of the exact route
// (simplex on every point, simplex_points above the sample count): binning moves the start
// only. 20,000 samples.
TEST(OrificeFitTest, BinnedSimplexReachesTheExactOptimum) {
  SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;
  const FlowPoints points = testing::MakeContinuousSamples(truth, 20000);
  OrificeFitOptions binned_options;
  binned_options.simplex_points = 1024;
  OrificeFitOptions exact_options;
  exact_options.simplex_points = 40000;
  const auto binned = FitModifiedOrifice(points, binned_options);
  const auto exact = FitModifiedOrifice(points, exact_options);
  ASSERT_TRUE(binned && exact);
  ASSERT_EQ(binned->summary.termination, Termination::kConverged);
  ASSERT_EQ(exact->summary.termination, Termination::kConverged);
  // Both Ceres solves stop on a relative cost change of 1e-12 at one optimum: the coefficients
  // agree far inside their standard errors (~1e-3 relative here).
  constexpr double kSameOptimum = 1e-6;
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(testing::IsNearRelative(binned->model.c[i], exact->model.c[i], kSameOptimum, "C"));
  }
}

// The passes over the points share their chunks among threads; the chunks and the order their
// sums are added in depend on the data only, so the fit is the same bit for bit on 1, 2 or any
// number of threads (squared and robust loss), and it recovers the law. 120,000 samples with
// every x distinct: per-point passes, cut into chunks.
TEST(OrificeFitTest, SameFitBitForBitOnAnyThreadCount) {
  SyntheticFlowOptions truth;
  const FlowPoints points = testing::MakeContinuousSamples(truth, 120000);
  for (const RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber}) {
    OrificeFitOptions options;
    options.loss = loss;
    options.threads = 1;
    const auto one = FitModifiedOrifice(points, options);
    ASSERT_TRUE(one.has_value()) << one.error().message;
    EXPECT_EQ(one->summary.termination, Termination::kConverged) << one->summary.message;
    EXPECT_LT(RmsRelativeErrorOverDomain(one->model, truth.truth), kDomainRmsTolerance);
    for (const unsigned threads : {2u, std::max(3u, std::thread::hardware_concurrency())}) {
      options.threads = threads;
      const auto many = FitModifiedOrifice(points, options);
      ASSERT_TRUE(many.has_value()) << many.error().message;
      for (int i = 0; i < 6; ++i) EXPECT_EQ(many->model.c[i], one->model.c[i]) << "C" << i + 1 << ", " << threads;
      EXPECT_EQ(many->summary.final_cost, one->summary.final_cost) << threads;
      EXPECT_EQ(many->standard_error, one->standard_error) << threads;
      // The baselines' metrics (the predictions of every model).
      for (const auto member :
           {&OrificeFit::fit, &OrificeFit::simplex, &OrificeFit::curve_fit, &OrificeFit::turbulent}) {
        const FlowMetrics& a = (*many).*member;
        const FlowMetrics& b = (*one).*member;
        EXPECT_EQ(a.rmse_m3_per_s, b.rmse_m3_per_s) << threads;
        EXPECT_EQ(a.mean_rsre_pct, b.mean_rsre_pct) << threads;
        EXPECT_EQ(a.per_spool_mean_rsre_pct, b.per_spool_mean_rsre_pct) << threads;
      }
      EXPECT_EQ(many->turbulent_model.cd_w_m, one->turbulent_model.cd_w_m) << threads;
      EXPECT_EQ(many->groups.id, one->groups.id) << threads;
    }
  }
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

TEST(OrificeFitTest, OneSpoolPositionIsReportedUnidentifiableAfterEveryResolution) {
  SyntheticFlowOptions truth;
  truth.x_m = {1.2e-4};
  truth.spike_probability = 0.0;
  const FlowPoints points = MakeSyntheticSamples(truth, 900);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kUnidentifiable);
  EXPECT_EQ(fit->summary.BriefReport(),
            "unidentifiable after 3 iterations, cost 2.0e-01 -> 2.0e-01: the data do not determine every "
            "coefficient: singular value ratio 0 < 1e-07 along -0.29 C1 +0.96 C2; -0.30 C4 +0.95 C5; +1.00 C3; "
            "+1.00 C6 (1 spool position(s): the exponents C3, C6 need at least 3) - unresolved: the other "
            "starts and the huber loss are degenerate too");
  EXPECT_LT(fit->identifiability.reciprocal_condition, 1e-7);
  EXPECT_FALSE(fit->covariance.has_value());
  // Fewer than three positions: no reduced model is tried (the exponents need three).
  EXPECT_EQ(fit->summary.message,
            "the data do not determine every coefficient: singular value ratio 0 < 1e-07 along "
            "-0.29 C1 +0.96 C2; -0.30 C4 +0.95 C5; +1.00 C3; +1.00 C6 (1 spool position(s): the "
            "exponents C3, C6 need at least 3) - unresolved: the other starts and the huber loss are "
            "degenerate too");
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kNone);
}

TEST(OrificeFitTest, NegligibleExponentialTermsAtTheBestStartAreResolved) {
  // Exponential amplitudes 1e-12 of the constant terms over the recorded range: the best start's
  // optimum is degenerate; another start's is determined and still predicts the law.
  SyntheticFlowOptions truth;
  truth.truth = {2.0661e-11, 2.0661e-23, -11598.0, 6.313e-4, 6.313e-16, -12785.0};
  truth.spike_probability = 0.0;
  const FlowPoints points = MakeSyntheticSamples(truth, 2000);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kOtherStart);
  EXPECT_EQ(fit->resolution.start, "thesis S0 (Sec. 3.2.3), scaled");
  EXPECT_NE(fit->resolution.reason.find("C3"), std::string::npos) << fit->resolution.reason;
  EXPECT_TRUE(fit->identifiability.identifiable);
  EXPECT_LT(RmsRelativeErrorOverDomain(fit->model, truth.truth), kDomainRmsTolerance);
}

TEST(OrificeFitTest, TooFewPointsIsBadInput) {
  FlowPoints points;
  for (int i = 0; i < 5; ++i) points.AddSample(1e-4 * (i + 1), 1e6, 1e-4);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().message, "expected at least 7 operating points for six coefficients, got 5");
}

}  // namespace
}  // namespace valvemap

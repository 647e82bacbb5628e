// A fit that never dead-ends silently: a degenerate best optimum is resolved (other start,
// huber loss, reduced model) and said so; held coefficients (--fix) stay exactly at their value.
#include <gtest/gtest.h>

#include <cmath>

#include "log/csv_reader.h"
#include "orifice/orifice_fit.h"
#include "orifice/scaled_orifice_problem.h"
#include "orifice/test/spool_law_recording.h"
#include "orifice/test/synthetic_flow.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;
using testing::SpoolLawBench;

FlowPoints SteadyWindowPoints(const std::string& csv) {
  std::vector<std::string> warnings;
  const auto recording = ParseRecording(csv, "bench.csv", ReadOptions{}, &warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  FlowPoints points;
  const auto source = AppendFlowPoints(*recording, FlowPointOptions{}, &points, &warnings);
  EXPECT_TRUE(source.has_value()) << source.error().message;
  return points;
}

// Mean |Q_model / Q_true - 1| in % over the recorded grid (eq 3.15 against the noise-free law).
double MeanRsreAgainstTruth(const ModifiedOrifice& model, const SpoolLawBench& bench) {
  double sum = 0.0;
  for (double x : bench.grid.x_m) {
    for (double dp : bench.grid.dp_Pa) sum += std::abs(model.Flow(x, dp) / bench.TrueFlow(x, dp) - 1.0);
  }
  return 100.0 * sum / static_cast<double>(bench.grid.x_m.size() * bench.grid.dp_Pa.size());
}

// Today's fit on these recordings stopped unidentifiable; now it removes the term the weak
// direction points at, C2 e^{C3 x}, and writes the reduced law.
TEST(OrificeFitResolutionTest, DegenerateBestOptimumOfASpoolLawGivesAReducedModel) {
  const SpoolLawBench bench;
  const FlowPoints points = SteadyWindowPoints(bench.Recording());
  ASSERT_EQ(points.size(), 104u);
  const auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kReduced);
  EXPECT_EQ(fit->resolution.reason,
            "the data do not determine every coefficient: singular value ratio 1.48e-08 < 1e-07 "
            "along +1.00 C2 at the optimum of thesis S0 (Sec. 3.2.3), scaled");
  EXPECT_EQ(fit->resolution.removed, (std::vector<std::string>{"C2", "C3"}));
  EXPECT_EQ(fit->resolution.start, "curve-fit route (eqs 3.5-3.7)");
  // The removed term is exactly absent from the law the model evaluates.
  EXPECT_EQ(fit->model.c[1], 0.0);
  EXPECT_EQ(fit->model.c[2], 0.0);
  EXPECT_TRUE(fit->removed[1] && fit->removed[2]);
  EXPECT_EQ(fit->standard_error[1], 0.0);
  EXPECT_EQ(fit->standard_error[2], 0.0);
  // The four remaining coefficients are determined.
  EXPECT_TRUE(fit->identifiability.identifiable);
  EXPECT_EQ(fit->identifiability.singular_values.size(), 4u);
  ASSERT_TRUE(fit->covariance.has_value());
  for (int i : {0, 3, 4, 5}) EXPECT_GT(fit->standard_error[i], 0.0) << "C" << i + 1;
  // Against the noise-free law at the recorded points: 8.64 % (the degenerate six-term optimum
  // reached 6.7 % on the data), far below the classical orifice (33.3 % on the data).
  constexpr double kMeasuredMeanRsrePct = 8.64;
  constexpr double kRsreTolerancePct = 0.05;  // the figure's last printed digit
  EXPECT_NEAR(MeanRsreAgainstTruth(fit->model, bench), kMeasuredMeanRsrePct, kRsreTolerancePct);
  constexpr double kRequiredImprovement = 3.0;  // the modified equation's acceptance (docs/valvemap.md)
  EXPECT_GT(fit->turbulent.mean_rsre_pct, kRequiredImprovement * fit->fit.mean_rsre_pct);
}

// The weak direction chooses the term: a more laminar, leakier valve degenerates along C5, and
// the reduction removes b(x)'s term C5 e^{C6 x} instead.
TEST(OrificeFitResolutionTest, TheReductionFollowsTheWeakDirection) {
  SpoolLawBench bench;
  bench.rig.metering_edge.critical_flow_number = 3000.0;
  bench.rig.metering_edge.radial_clearance_m = 10e-6;
  for (double& x : bench.grid.x_m) x -= 0.05e-3;  // 0.25..2.65 mm
  const auto fit = FitModifiedOrifice(SteadyWindowPoints(bench.Recording()), OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kReduced);
  EXPECT_NE(fit->resolution.reason.find("along +1.00 C5 at the optimum of"), std::string::npos)
      << fit->resolution.reason;
  EXPECT_EQ(fit->resolution.removed, (std::vector<std::string>{"C5", "C6"}));
  EXPECT_EQ(fit->model.c[4], 0.0);
  EXPECT_EQ(fit->model.c[5], 0.0);
  EXPECT_TRUE(fit->identifiability.identifiable);
  // Measured: 4.33 % against the noise-free law, the classical orifice 17.6 % on the data.
  constexpr double kMeasuredMeanRsrePct = 4.33;
  constexpr double kRsreTolerancePct = 0.05;  // the figure's last printed digit
  EXPECT_NEAR(MeanRsreAgainstTruth(fit->model, bench), kMeasuredMeanRsrePct, kRsreTolerancePct);
}

// Neighbours of the bench set where a lower rung of the resolution suffices.
TEST(OrificeFitResolutionTest, AnIdentifiableOtherStartIsUsedFirst) {
  SpoolLawBench bench;
  bench.rig.metering_edge.critical_flow_number = 30000.0;
  bench.rig.metering_edge.radial_clearance_m = 5e-6;
  for (double& x : bench.grid.x_m) x -= 0.05e-3;  // 0.25..2.65 mm
  const auto fit = FitModifiedOrifice(SteadyWindowPoints(bench.Recording()), OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kOtherStart);
  EXPECT_EQ(fit->resolution.start, "curve-fit route (eqs 3.5-3.7)");
  EXPECT_EQ(fit->starts[fit->best_start].name, fit->resolution.start);
  EXPECT_NE(fit->resolution.reason.find("along +1.00 C2 at the optimum of thesis S0"), std::string::npos)
      << fit->resolution.reason;
  EXPECT_TRUE(fit->identifiability.identifiable);
  EXPECT_EQ(fit->identifiability.singular_values.size(), 6u);
}

TEST(OrificeFitResolutionTest, TheHuberLossIsTriedBeforeAReduction) {
  SpoolLawBench bench;
  bench.rig.metering_edge.radial_clearance_m = 4e-6;
  bench.grid.dp_Pa.clear();
  for (int i = 0; i < 8; ++i) bench.grid.dp_Pa.push_back(1e6 + 1e6 * i);  // 1..8 MPa
  const auto fit = FitModifiedOrifice(SteadyWindowPoints(bench.Recording()), OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kRobustLoss);
  EXPECT_EQ(fit->loss, RobustLoss::kHuber);
  EXPECT_GT(fit->loss_scale, 0.0);
  EXPECT_TRUE(fit->identifiability.identifiable);
  EXPECT_TRUE(fit->resolution.removed.empty());
}

// One pressure drop: m(x) dP and b(x) cannot be told apart, with or without the exponential
// terms, so no identifiable map exists and the fit says everything it tried.
TEST(OrificeFitResolutionTest, NoIdentifiableMapAtAllStaysUnidentifiable) {
  testing::SyntheticFlowOptions truth;
  truth.dp_Pa = {3e6};
  truth.spike_probability = 0.0;
  const auto fit = FitModifiedOrifice(testing::MakeSyntheticSamples(truth, 1400), OrificeFitOptions{});
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->summary.termination, Termination::kUnidentifiable);
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kNone);
  EXPECT_FALSE(fit->covariance.has_value());
  EXPECT_EQ(fit->summary.message,
            "the data do not determine every coefficient: singular value ratio 3.42e-12 < 1e-07 "
            "along -0.71 C1 +0.71 C4; +1.00 C3 - unresolved: the other starts, the huber loss and "
            "every reduced model are degenerate too");
}

// The projection with held linear coefficients: holding two of them at the free projection's
// values returns the same other two (the restricted normal equations have the same solution),
// and holding one elsewhere costs more and keeps its value exactly.
TEST(ScaledOrificeProblemTest, HeldLinearCoefficientsLeaveTheRestOfTheProjection) {
  testing::SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;
  const FlowPoints points = testing::MakeSyntheticSamples(truth, 3000);
  const std::vector<double> w(points.size(), 1.0);
  const OrificeScales scales{0.28e-3, 6.9e6, 7e-4};
  const ScaledOrificeProblem problem(points.x_m, points.dp_Pa, points.q_m3_per_s, w, Weighting::kRelative, scales);
  const auto p = scales.ScaledFromSi(thesis::kOptimizedCoefficients);
  double free_cost = 0.0;
  const auto free = problem.ProjectLinear(p[2], p[5], &free_cost);
  const std::array<std::optional<double>, 4> two_held = {free[0], std::nullopt, free[3], std::nullopt};
  double held_cost = 0.0;
  const auto held = problem.ProjectLinear(p[2], p[5], &held_cost, &two_held);
  EXPECT_EQ(held[0], free[0]);
  EXPECT_EQ(held[3], free[3]);
  // A 2x2 against a 4x4 solve of the same well-conditioned system: round-off.
  constexpr double kSolveRoundOff = 1e-8;
  EXPECT_TRUE(IsNearRelative(held[1], free[1], kSolveRoundOff, "b2"));
  EXPECT_TRUE(IsNearRelative(held[4], free[4], kSolveRoundOff, "b5"));
  EXPECT_TRUE(IsNearRelative(held_cost, free_cost, kSolveRoundOff, "cost"));
  const std::array<std::optional<double>, 4> off = {1.2 * free[0], std::nullopt, std::nullopt, std::nullopt};
  double off_cost = 0.0;
  const auto off_projection = problem.ProjectLinear(p[2], p[5], &off_cost, &off);
  EXPECT_EQ(off_projection[0], 1.2 * free[0]);
  EXPECT_GT(off_cost, free_cost);
}

// --fix on data whose true law is eq 3.8 (no spikes): a held coefficient comes out exactly as
// given, the others recover the truth within three of their standard errors.
void ExpectHeldFitRecoversTheRest(const HeldCoefficients& held, std::size_t free) {
  testing::SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;
  const FlowPoints points = testing::MakeSyntheticSamples(truth, 5000);
  OrificeFitOptions options;
  options.fixed = held;
  const auto fit = FitModifiedOrifice(points, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
  EXPECT_EQ(fit->resolution.kind, ResolutionKind::kNone);
  EXPECT_EQ(fit->identifiability.singular_values.size(), free);
  ASSERT_TRUE(fit->covariance.has_value());
  constexpr double kStandardErrors = 3.0;  // 99.7 % per coefficient under Gaussian noise
  for (int i = 0; i < 6; ++i) {
    if (held[i]) {
      EXPECT_EQ(fit->model.c[i], *held[i]) << "C" << i + 1;
      EXPECT_TRUE(fit->fixed[i]);
      EXPECT_EQ(fit->standard_error[i], 0.0);
      EXPECT_EQ(fit->correlation(i, i), 0.0);
    } else {
      EXPECT_GT(fit->standard_error[i], 0.0) << "C" << i + 1;
      EXPECT_LT(std::abs(fit->model.c[i] - truth.truth[i]), kStandardErrors * fit->standard_error[i])
          << "C" << i + 1 << " = " << fit->model.c[i] << " vs " << truth.truth[i];
    }
  }
}

TEST(OrificeFitFixTest, HeldExponentAtItsTrueValue) {
  HeldCoefficients held;
  held[2] = thesis::kOptimizedCoefficients[2];
  ExpectHeldFitRecoversTheRest(held, 5);
}

TEST(OrificeFitFixTest, HeldLinearCoefficientAtItsTrueValue) {
  HeldCoefficients held;
  held[3] = thesis::kOptimizedCoefficients[3];
  ExpectHeldFitRecoversTheRest(held, 5);
}

TEST(OrificeFitFixTest, BothExponentsHeldLeaveTheProjectionAlone) {
  HeldCoefficients held;
  held[2] = thesis::kOptimizedCoefficients[2];
  held[5] = thesis::kOptimizedCoefficients[5];
  ExpectHeldFitRecoversTheRest(held, 4);
}

TEST(OrificeFitFixTest, AHeldValueOffTheTruthComesOutExactly) {
  testing::SyntheticFlowOptions truth;
  const FlowPoints points = testing::MakeSyntheticSamples(truth, 2000);
  OrificeFitOptions options;
  options.fixed[0] = 1.25 * thesis::kOptimizedCoefficients[0];
  const auto fit = FitModifiedOrifice(points, options);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->model.c[0], 1.25 * thesis::kOptimizedCoefficients[0]);
  for (const FitStart& start : fit->starts) {
    if (start.available) {
      EXPECT_EQ(start.refined_c[0], *options.fixed[0]) << start.name;
    }
  }
}

TEST(OrificeFitFixTest, AllSixHeldIsAUsageError) {
  OrificeFitOptions options;
  for (auto& v : options.fixed) v = 1.0;
  const auto valid = options.Validate();
  ASSERT_FALSE(valid.has_value());
  EXPECT_EQ(valid.error().message, "at least one coefficient must stay free, all six are held");
}

}  // namespace
}  // namespace valvemap

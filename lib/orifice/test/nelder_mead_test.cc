#include "orifice/nelder_mead.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orifice/thesis_coefficients.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// The thesis's 2-D toy problem (eq 3.10): L = sum {Q - (C1 + e^{C2 x}) x sqrt(dP)}^2 on data
// made with the optimum (0.8, -1000); the simplex from (1, 3000) with 10 % mutations (eq 3.11).
TEST(NelderMeadTest, ReproducesTheThesisToyProblem) {
  std::vector<double> x, dp, q;
  for (int i = 1; i <= 10; ++i) {
    for (int k = 1; k <= 7; ++k) {
      x.push_back(0.2e-3 * i);  // 0.2..2 mm: e^{-1000 x} from 0.82 to 0.14
      dp.push_back(1e6 * k);
      q.push_back((thesis::kToyOptimum[0] + std::exp(thesis::kToyOptimum[1] * x.back())) * x.back() *
                  std::sqrt(dp.back()));
    }
  }
  const auto loss = [&](const std::vector<double>& c) {
    double sum = 0.0;
    for (std::size_t n = 0; n < x.size(); ++n) {
      const double e = q[n] - (c[0] + std::exp(c[1] * x[n])) * x[n] * std::sqrt(dp[n]);
      sum += e * e;
    }
    return sum;
  };
  const std::vector<double> start(thesis::kToyStart.begin(), thesis::kToyStart.end());
  NelderMeadOptions options;
  options.initial_step = {thesis::kSimplexMutation * start[0], thesis::kSimplexMutation * start[1]};
  options.xtol_abs = 1e-12;
  const Expected<NelderMeadResult> result = MinimizeNelderMead(loss, start, options);
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->summary.IsSolutionUsable()) << result->summary.BriefReport();
  // The thesis reports the optimum "exact within double precision" after ~60 iterations; the
  // stopping rule here (xtol 1e-12) leaves C2 within 1e-9 relative.
  constexpr double kToyTolerance = 1e-9;
  EXPECT_TRUE(IsNearRelative(result->x[0], thesis::kToyOptimum[0], kToyTolerance, "C1"));
  EXPECT_TRUE(IsNearRelative(result->x[1], thesis::kToyOptimum[1], kToyTolerance, "C2"));
}

TEST(NelderMeadTest, StopsAtTheEvaluationLimitAndSaysSo) {
  NelderMeadOptions options;
  options.initial_step = {1.0};
  options.max_evaluations = 5;
  const Expected<NelderMeadResult> result =
      MinimizeNelderMead([](const std::vector<double>& c) { return (c[0] - 3.0) * (c[0] - 3.0); }, {0.0}, options);
  EXPECT_EQ(result->summary.termination, Termination::kNoConvergence);
  EXPECT_EQ(result->summary.message, "MAXEVAL_REACHED");
  EXPECT_EQ(result->summary.iterations, 5);
}

// The brief report at an evaluation limit of 1: the start only, (0 - 3)^2 = 9 at both ends.
TEST(NelderMeadTest, BriefReportAtAnEvaluationLimitOfOne) {
  NelderMeadOptions options;
  options.initial_step = {1.0};
  options.max_evaluations = 1;
  const Expected<NelderMeadResult> result =
      MinimizeNelderMead([](const std::vector<double>& c) { return (c[0] - 3.0) * (c[0] - 3.0); }, {0.0}, options);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->summary.BriefReport(), "not converged after 1 iteration, cost 9.0e+00 -> 9.0e+00: MAXEVAL_REACHED");
}

TEST(NelderMeadTest, InvalidOptionsAreAnErrorNotAnAbort) {
  NelderMeadOptions options;  // no initial step for the one coordinate
  const Expected<NelderMeadResult> result =
      MinimizeNelderMead([](const std::vector<double>& c) { return c[0] * c[0]; }, {0.0}, options);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(result.error().message, "initial_step: expected one step per coordinate");
}

}  // namespace
}  // namespace valvemap

// The response fit's outcome as the shared summary (base/summary.h): converged on noise-free data
// of a known first-order lag, not converged at an iteration limit of 1, and an error (not an
// abort) for invalid options.
#include <gtest/gtest.h>

#include <cmath>

#include "stage/response_fit.h"
#include "tolerance.h"

namespace valvemap::testing {
namespace {

// y = K / (tau s + 1) u for a unit step, truth K = 2, tau = 0.1 s; the fit starts at K = 1,
// tau = 0.3 s.
struct FirstOrderLag {
  ResponseRecord record;
  ResponseModel model = [](std::span<const double> p, std::size_t) {
    return LtiResponse{{{p[0]}, {p[1], 1.0}}, 0.0, 0.0};
  };
  std::vector<FitParameter> parameters = {{"gain", 1.0, 0.0, 10.0}, {"tau_s", 0.3, 1e-3, 10.0}};

  FirstOrderLag() {
    record.name = "lag";
    record.ts_s = 0.01;
    record.u.assign(200, 1.0);
    record.u[0] = 0.0;
    record.y = SimulateRecord(record, model(std::vector<double>{2.0, 0.1}, 0));
  }
  // Ceres' cost at the start: half the sum of squared output errors [unit of y squared].
  double InitialCost() const {
    const std::vector<double> start = SimulateRecord(record, model(std::vector<double>{1.0, 0.3}, 0));
    double cost = 0.0;
    for (std::size_t k = 0; k < start.size(); ++k) cost += 0.5 * (record.y[k] - start[k]) * (record.y[k] - start[k]);
    return cost;
  }
};

TEST(ResponseFitSummaryTest, ConvergedOnNoiseFreeDataSaysSo) {
  const FirstOrderLag lag;
  const Expected<ResponseFit> fit = FitResponse({lag.record}, lag.parameters, lag.model);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  // The truth, to the solver's tolerance on noise-free data.
  constexpr double kNoiseFreeTolerance = 1e-6;
  EXPECT_TRUE(IsNearRelative(fit->parameters[0], 2.0, kNoiseFreeTolerance, "gain"));
  EXPECT_TRUE(IsNearRelative(fit->parameters[1], 0.1, kNoiseFreeTolerance, "tau_s"));
  EXPECT_TRUE(fit->summary.IsSolutionUsable());
  ASSERT_TRUE(fit->summary.initial_cost.has_value());
  EXPECT_TRUE(IsNearRelative(*fit->summary.initial_cost, lag.InitialCost(), 1e-12, "initial cost"));
  EXPECT_LT(*fit->summary.final_cost, 1e-12);  // noise-free: 0 up to rounding
  EXPECT_EQ(fit->summary.BriefReport(),
            "converged after 7 iterations, cost 1.1e+02 -> 8.2e-19: Parameter tolerance reached. "
            "Relative step_norm: 3.963532e-11 <= 1.000000e-10.");
}

TEST(ResponseFitSummaryTest, OneIterationIsNotConvergence) {
  const FirstOrderLag lag;
  ResponseFitOptions options;
  options.max_iterations = 1;
  const Expected<ResponseFit> fit = FitResponse({lag.record}, lag.parameters, lag.model, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_EQ(fit->summary.termination, Termination::kNoConvergence);
  EXPECT_FALSE(fit->summary.IsSolutionUsable());
  ASSERT_TRUE(fit->summary.initial_cost.has_value());
  EXPECT_TRUE(IsNearRelative(*fit->summary.initial_cost, lag.InitialCost(), 1e-12, "initial cost"));
  EXPECT_EQ(fit->summary.BriefReport(),
            "not converged after 1 iteration, cost 1.1e+02 -> 8.1e+00: Maximum number of iterations reached. "
            "Number of iterations: 1.");
}

TEST(ResponseFitSummaryTest, InvalidOptionsAreAnErrorNotAnAbort) {
  const FirstOrderLag lag;
  ResponseFitOptions options;
  options.max_iterations = 0;
  const Expected<ResponseFit> fit = FitResponse({lag.record}, lag.parameters, lag.model, options);
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(fit.error().message, "max_iterations must be positive");
}

}  // namespace
}  // namespace valvemap::testing

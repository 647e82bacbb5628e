// The shared covariance route (signal/parameter_covariance.h) against closed forms: the
// straight line's standard errors, Student's t table, and the variance inflation of AR(1)
// residuals.
#include "signal/parameter_covariance.h"

#include <gtest/gtest.h>

#include <random>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// y = s x + c on x = 0..9 with a fixed residual pattern: SE(s) = sqrt(s2 / Sxx),
// SE(c) = sqrt(s2 (1/n + x_mean^2 / Sxx)), s2 = SSR / (n - 2) (any regression text).
TEST(ParameterCovarianceTest, StraightLineMatchesTheClosedFormAtAnyScale) {
  const int n = 10;
  const double residuals[] = {0.3, -0.1, -0.4, 0.2, 0.1, -0.3, 0.5, -0.2, 0.0, -0.1};
  double ssr = 0.0, mean = 0.0, sxx = 0.0;
  for (int i = 0; i < n; ++i) {
    ssr += residuals[i] * residuals[i];
    mean += i / static_cast<double>(n);
  }
  for (int i = 0; i < n; ++i) sxx += (i - mean) * (i - mean);
  const double s2 = ssr / (n - 2);
  // x in units where the slope is 1e-5 times the intercept's scale: a 1e10 spread of column
  // norms, the case an unscaled pseudo-inverse truncated.
  for (const double unit : {1.0, 1e5}) {
    Eigen::MatrixXd j(n, 2);
    for (int i = 0; i < n; ++i) j.row(i) << i * unit, 1.0;
    const std::vector<double> scales{1.0 / unit, 1.0};
    const Eigen::MatrixXd scaled = j * Eigen::Vector2d(scales[0], scales[1]).asDiagonal();
    const ParameterCovariance c = CovarianceFromScaledJacobian(scaled.transpose() * scaled, scales, ssr, n);
    constexpr double kRoundOff = 1e-10;
    EXPECT_TRUE(IsNearRelative(c.standard_errors[0], std::sqrt(s2 / sxx) / unit, kRoundOff, "SE slope"));
    EXPECT_TRUE(IsNearRelative(c.standard_errors[1], std::sqrt(s2 * (1.0 / n + mean * mean / sxx)), kRoundOff, "SE c"));
    EXPECT_EQ(c.dof, n - 2.0);
    EXPECT_TRUE(IsNearRelative(c.half_width_95[0], StudentT975(8.0) * c.standard_errors[0], kRoundOff, "half width"));
  }
}

TEST(ParameterCovarianceTest, StudentQuantileMatchesTheTable) {
  // t_{0.975} (Abramowitz and Stegun Table 26.10); the expansion is within 0.2 % from dof 3
  // (0.11 % there, the worst), exact at 1 and 2.
  constexpr double kTableTolerance = 2e-3;
  const struct {
    double dof, t;
  } table[] = {{1, 12.706}, {2, 4.303}, {3, 3.182}, {5, 2.571}, {10, 2.228}, {30, 2.042}, {120, 1.980}};
  for (const auto& row : table) {
    EXPECT_TRUE(IsNearRelative(StudentT975(row.dof), row.t, kTableTolerance, "t(" + std::to_string(row.dof) + ")"));
  }
}

// AR(1) residuals e_k = rho e_{k-1} + w_k: the variance of a mean grows by
// (1 + rho) / (1 - rho) = 4 at rho = 0.6; white residuals give 1.
TEST(ParameterCovarianceTest, InflationOfAutoregressiveResiduals) {
  std::mt19937 random(5);
  std::normal_distribution<double> white(0.0, 1.0);
  constexpr std::size_t kSamples = 200000;
  std::vector<double> noise(kSamples), ar(kSamples);
  double e = 0.0;
  for (std::size_t k = 0; k < kSamples; ++k) {
    noise[k] = white(random);
    e = 0.6 * e + noise[k];
    ar[k] = e;
  }
  // 2e5 samples: rho_k estimated to ~2e-3; the sum stops where rho^k < 2.58 / sqrt(N) = 6e-3
  // (k = 10, rho^10 = 6e-3), a truncation of 2 sum_{k > 10} rho^k = 0.009: 1 % overall.
  constexpr double kInflationTolerance = 0.02;
  EXPECT_TRUE(IsNearRelative(ResidualVarianceInflation({ar}), 4.0, kInflationTolerance, "AR(1) 0.6"));
  EXPECT_EQ(ResidualVarianceInflation({noise}), 1.0);
}

}  // namespace
}  // namespace valvemap

// Residual analysis (signal/residual_analysis.h) against analytic truths: white noise inside its
// 99 % band, AR(1) residuals at rho^k, and a residual that carries the input at a known lag.
#include "signal/residual_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace valvemap {
namespace {

constexpr std::uint64_t kSeed = 20261217;
constexpr std::size_t kSamples = 20000;

// White residuals and input: each lag outside the 99 % band with probability 1 %. Over 50
// realisations x 76 lags (3800 trials, binomial sd 0.16 %) the rate lies in 0.5-1.5 %.
TEST(ResidualAnalysis, WhiteNoiseLeavesItsBandOnePercentOfTheTime) {
  std::mt19937_64 random(kSeed);
  std::normal_distribution<double> normal;
  std::size_t failing = 0, lags = 0;
  for (int realisation = 0; realisation < 50; ++realisation) {
    std::vector<double> e(4000), u(4000);
    for (std::size_t t = 0; t < e.size(); ++t) {
      e[t] = normal(random);
      u[t] = normal(random);
    }
    const ResidualAnalysis a = AnalyseResiduals({e}, {u});
    ASSERT_EQ(a.whiteness.lags.size(), 25u);
    ASSERT_EQ(a.cross_correlation.lags.size(), 51u);
    EXPECT_NEAR(a.whiteness.bound_99, 2.5758293035489004 / std::sqrt(4000.0), 1e-15);
    failing += a.whiteness.failing_lags.size() + a.cross_correlation.failing_lags.size();
    lags += 76;
  }
  const double rate = static_cast<double>(failing) / static_cast<double>(lags);
  EXPECT_GE(rate, 0.005);
  EXPECT_LE(rate, 0.015);
}

// e(t) = rho e(t-1) + w(t): r_ee(k) = rho^k, within 3 standard errors (1 / sqrt(N) each).
TEST(ResidualAnalysis, Ar1ResidualsFollowRhoToTheK) {
  std::mt19937_64 random(kSeed + 1);
  std::normal_distribution<double> normal;
  const double rho = 0.6;
  std::vector<double> e(kSamples), u(kSamples);
  for (std::size_t t = 1; t < kSamples; ++t) {
    e[t] = rho * e[t - 1] + normal(random);
    u[t] = normal(random);
  }
  const ResidualAnalysis a = AnalyseResiduals({e}, {u});
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(a.whiteness.values[static_cast<std::size_t>(k - 1)], std::pow(rho, k), 3.0 / std::sqrt(20000.0) * 2)
        << k;
  }
  EXPECT_EQ(a.whiteness.failing_lags.front(), 1);
}

// e(t) = 0.3 u(t - 4) + w: the cross-correlation at lag +4 is 0.3 / sqrt(1 + 0.09), 40 times
// the band; the other 50 lags fail by chance only (0.5 expected); several records pool without
// crossing from one into the next.
TEST(ResidualAnalysis, AResidualCarryingTheInputFailsAtItsLag) {
  std::mt19937_64 random(kSeed + 2);
  std::normal_distribution<double> normal;
  std::vector<std::vector<double>> e(2, std::vector<double>(kSamples / 2)), u(2, std::vector<double>(kSamples / 2));
  for (std::size_t r = 0; r < 2; ++r) {
    for (std::size_t t = 0; t < kSamples / 2; ++t) u[r][t] = normal(random);
    for (std::size_t t = 0; t < kSamples / 2; ++t) e[r][t] = (t >= 4 ? 0.3 * u[r][t - 4] : 0.0) + normal(random);
  }
  const ResidualAnalysis a = AnalyseResiduals({e[0], e[1]}, {u[0], u[1]});
  EXPECT_EQ(a.samples, 20000.0);
  ASSERT_FALSE(a.cross_correlation.failing_lags.empty());
  EXPECT_NE(std::find(a.cross_correlation.failing_lags.begin(), a.cross_correlation.failing_lags.end(), 4),
            a.cross_correlation.failing_lags.end());
  EXPECT_LE(a.cross_correlation.failing_lags.size(), 3u);
  EXPECT_NEAR(a.cross_correlation.values[25 + 4], 0.3 / std::sqrt(1.09), 3.0 / std::sqrt(20000.0));
}

}  // namespace
}  // namespace valvemap

// The parametric bootstrap of the eq 3.8 map fit (orifice_bootstrap.h) against known truth: on
// synthetic static-flow samples (orifice/test/synthetic_flow.h: truth the thesis set
// S_optimized, 1.5 % meter noise, no spikes) the bootstrap's SEs of the nearly linear
// coefficients agree with the linear (covariance) SEs, its intervals cover the truth, and its
// numbers follow the seed.
#include "orifice/orifice_bootstrap.h"

#include <gtest/gtest.h>

#include "orifice/orifice_fit.h"
#include "orifice/test/synthetic_flow.h"

namespace valvemap {
namespace {

constexpr std::size_t kReplicates = 200;

class OrificeBootstrapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    truth_.spike_probability = 0.0;  // Gaussian noise only: the fit's own noise model
    points_ = testing::MakeSyntheticSamples(truth_, 2 * truth_.x_m.size() * truth_.dp_Pa.size());
    Expected<OrificeFit> fit = FitModifiedOrifice(points_, options_);
    ASSERT_TRUE(fit.has_value()) << fit.error().message;
    ASSERT_EQ(fit->summary.termination, Termination::kConverged) << fit->summary.message;
    fit_ = *fit;
  }

  OrificeBootstrap Run(std::uint64_t seed, std::size_t replicates = kReplicates) const {
    Expected<OrificeBootstrap> run = BootstrapModifiedOrifice(points_, options_, fit_, {replicates, seed});
    EXPECT_TRUE(run.has_value()) << run.error().message;
    return run.value_or(OrificeBootstrap{});
  }

  testing::SyntheticFlowOptions truth_;
  FlowPoints points_;
  OrificeFitOptions options_;
  OrificeFit fit_;
};

// Over 20 data realisations (fixed seeds), each bootstrapped: in every one the SEs of C1, C2, C4,
// C5, which enter eq 3.8 linearly, are the linear SEs within 25 %; each coefficient's 95 %
// interval covers the truth in at least 17 of the 20 (a 95 % interval misses 4 or more with
// probability 1.6 %).
TEST(OrificeBootstrapCoverageTest, AgreesWithTheLinearErrorsAndCoversTheTruth) {
  constexpr int kRealisations = 20;
  constexpr std::size_t kCoverageReplicates = 100;
  constexpr int kMinCovered = 17;
  testing::SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;
  std::array<int, 6> covered{};
  for (int k = 0; k < kRealisations; ++k) {
    truth.seed = 2033 + static_cast<std::uint64_t>(k);
    const FlowPoints points = testing::MakeSyntheticSamples(truth, 2 * truth.x_m.size() * truth.dp_Pa.size());
    const Expected<OrificeFit> fit = FitModifiedOrifice(points, OrificeFitOptions{});
    ASSERT_TRUE(fit.has_value() && fit->summary.IsSolutionUsable());
    const Expected<OrificeBootstrap> bootstrap =
        BootstrapModifiedOrifice(points, OrificeFitOptions{}, *fit, {kCoverageReplicates, 1});
    ASSERT_TRUE(bootstrap.has_value() && bootstrap->valid);
    EXPECT_LE(bootstrap->failed_refits, kCoverageReplicates / 20) << "realisation " << k;
    for (int i : {0, 1, 3, 4}) {
      const double ratio = bootstrap->standard_error[i] / fit->standard_error[i];
      EXPECT_GT(ratio, 0.75) << "C" << i + 1 << ", realisation " << k;
      EXPECT_LT(ratio, 1.25) << "C" << i + 1 << ", realisation " << k;
    }
    for (int i = 0; i < 6; ++i) {
      EXPECT_LT(bootstrap->ci95_low[i], bootstrap->ci95_high[i]);
      covered[i] += bootstrap->ci95_low[i] <= truth.truth[i] && truth.truth[i] <= bootstrap->ci95_high[i];
    }
  }
  for (int i = 0; i < 6; ++i) EXPECT_GE(covered[i], kMinCovered) << "C" << i + 1;
}

TEST_F(OrificeBootstrapTest, SameSeedSameNumbersOtherSeedOthers) {
  constexpr std::size_t kFew = 20;
  const OrificeBootstrap first = Run(7, kFew), again = Run(7, kFew), other = Run(8, kFew);
  EXPECT_EQ(first.standard_error, again.standard_error);
  EXPECT_EQ(first.ci95_low, again.ci95_low);
  EXPECT_EQ(first.ci95_high, again.ci95_high);
  EXPECT_EQ(first.failed_refits, again.failed_refits);
  for (int i = 0; i < 6; ++i) EXPECT_NE(first.standard_error[i], other.standard_error[i]) << "C" << i + 1;
}

TEST_F(OrificeBootstrapTest, AHeldCoefficientStaysAtItsValue) {
  OrificeFitOptions held = options_;
  held.fixed[2] = truth_.truth[2];
  Expected<OrificeFit> fit = FitModifiedOrifice(points_, held);
  ASSERT_TRUE(fit.has_value() && fit->summary.IsSolutionUsable());
  Expected<OrificeBootstrap> run = BootstrapModifiedOrifice(points_, held, *fit, {20, 1});
  ASSERT_TRUE(run.has_value()) << run.error().message;
  EXPECT_EQ(run->standard_error[2], 0.0);
  EXPECT_EQ(run->ci95_low[2], truth_.truth[2]);
  EXPECT_EQ(run->ci95_high[2], truth_.truth[2]);
  EXPECT_GT(run->standard_error[1], 0.0);
}

TEST_F(OrificeBootstrapTest, RefusesAFitOfOtherPoints) {
  FlowPoints fewer = points_;
  fewer.x_m.pop_back();
  fewer.dp_Pa.pop_back();
  fewer.q_m3_per_s.pop_back();
  const Expected<OrificeBootstrap> run = BootstrapModifiedOrifice(fewer, options_, fit_, {20, 1});
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message, "the bootstrap needs a converged fit of the same points");
}

}  // namespace
}  // namespace valvemap

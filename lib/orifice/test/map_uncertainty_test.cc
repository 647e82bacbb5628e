// The valve map's output uncertainty (orifice/map_uncertainty.h) against closed forms: with only
// C4 in eq 3.8, Q = C4 x sqrt(dP), so var Q = (x sqrt(dP))^2 var C4, and the opening that passes
// Q, x = Q / (C4 sqrt(dP)), moves by dx/dC4 = -x / C4.
#include "orifice/map_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

namespace valvemap {
namespace {

constexpr double kC4 = 2.5e-5;     // m^2/(s Pa^0.5)
constexpr double kSigmaC4 = 5e-7;  // 2 % of C4
constexpr double kX_m = 2e-3, kDp_Pa = 4e6;
constexpr double kRelative = 1e-12;  // closed forms, exact derivatives (jets)

ModifiedOrifice LinearMap() {
  ModifiedOrifice model;
  model.c = {0.0, 0.0, 0.0, kC4, 0.0, 0.0};
  return model;
}

Matrix6 C4Covariance() {
  Matrix6 covariance = Matrix6::Zero();
  covariance(3, 3) = kSigmaC4 * kSigmaC4;
  return covariance;
}

TEST(MapUncertaintyTest, FlowVarianceIsTheCoefficientsThroughTheRegressor) {
  const double regressor = kX_m * std::sqrt(kDp_Pa);
  const double expected = regressor * regressor * kSigmaC4 * kSigmaC4;
  EXPECT_NEAR(FlowVariance(LinearMap(), C4Covariance(), kX_m, kDp_Pa), expected, kRelative * expected);
}

TEST(MapUncertaintyTest, PredictionBandAddsTheNewReadingsScatter) {
  const double noise = 1e-6;  // m^3/s
  const double regressor = kX_m * std::sqrt(kDp_Pa);
  const double expected = kNormal975 * std::sqrt(regressor * regressor * kSigmaC4 * kSigmaC4 + noise * noise);
  EXPECT_NEAR(PredictionHalfWidth95(LinearMap(), C4Covariance(), noise, kX_m, kDp_Pa), expected, kRelative * expected);
}

TEST(MapUncertaintyTest, SpoolBandIsTheInverseSensitivity) {
  const std::optional<double> half_width = SpoolHalfWidth95(LinearMap(), C4Covariance(), kX_m, kDp_Pa);
  ASSERT_TRUE(half_width.has_value());
  const double expected = kNormal975 * kX_m * kSigmaC4 / kC4;  // 1.96 x 2 % of 2 mm
  EXPECT_NEAR(*half_width, expected, kRelative * expected);
}

TEST(MapUncertaintyTest, NoSpoolBandWithoutALocalInverse) {
  ModifiedOrifice closing = LinearMap();
  closing.c[3] = -kC4;  // dQ/dx < 0
  EXPECT_FALSE(SpoolHalfWidth95(closing, C4Covariance(), kX_m, kDp_Pa).has_value());
}

// Rated flow C4 x_max sqrt(dP_max) and flow gain C4 sqrt(dP_mid), their bands 1.96 sigma_C4 times
// the same regressors; the gain's through central differences of the jet's dQ/dx (1e-6).
TEST(MapUncertaintyTest, RatedFlowAndFlowGainAreTheClosedForms) {
  ModifiedOrifice model = LinearMap();
  model.domain = {1e-3, 3e-3, 1e6, 5e6, 0.0, 0.0};
  const std::vector<MapFigure> figures = MapFigures(model, C4Covariance());
  ASSERT_EQ(figures.size(), 2u);
  const double rated_regressor = 3e-3 * std::sqrt(5e6), gain_regressor = std::sqrt(3e6);
  EXPECT_NEAR(figures[0].value, kC4 * rated_regressor, kRelative * kC4 * rated_regressor);
  EXPECT_NEAR(figures[0].half_width_95, kNormal975 * kSigmaC4 * rated_regressor,
              kRelative * kSigmaC4 * rated_regressor);
  EXPECT_EQ(figures[1].x_m, 2e-3);
  EXPECT_NEAR(figures[1].value, kC4 * gain_regressor, kRelative * kC4 * gain_regressor);
  EXPECT_NEAR(figures[1].half_width_95, kNormal975 * kSigmaC4 * gain_regressor, 1e-6 * kSigmaC4 * gain_regressor);
  EXPECT_TRUE(std::isnan(MapFigures(model, std::nullopt)[1].half_width_95));
}

}  // namespace
}  // namespace valvemap

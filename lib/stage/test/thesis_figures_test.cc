// The thesis's own figures from the thesis's model (stage/thesis_parameters.h).
#include <gtest/gtest.h>

#include "stage/main_stage.h"
#include "stage/primary_stage.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// "Dominant pole near -0.2 rad/s" (Sec. 2.2.3): the thesis rounds -k/beta* = -0.2048 to -0.2.
constexpr double kDominantPoleTolerance = 0.03;
// The corner plants are printed to 4 significant digits (eqs 2.37-2.38).
constexpr double kCornerTolerance = 0.01;
constexpr double kRoundingTolerance = 1e-9;

TEST(ThesisFiguresTest, DominantMainStagePoleIsAboutMinusPointTwo) {
  const MainStageModel stage = ThesisMainStage();
  EXPECT_TRUE(IsNearRelative(stage.DominantPole_rad_s(), thesis::kDominantPole_rad_s, kDominantPoleTolerance,
                             "dominant pole [rad/s]"));
  // Both poles real (heavily overdamped), the fast one beyond -8e4 rad/s.
  const auto poles = stage.Poles();
  ASSERT_EQ(poles.size(), 2u);
  EXPECT_EQ(poles[1].imag(), 0.0);
  EXPECT_LT(poles[1].real(), -8e4);
}

TEST(ThesisFiguresTest, PrimaryPoleIsMinusTwoHundred) {
  const TransferFunction g = ThesisPrimaryStage().TransferFunctionAt(4.48e6);
  EXPECT_TRUE(IsNearRelative(DominantPole(g).real(), -200.0, kRoundingTolerance, "primary pole [rad/s]"));
  // K_p at 4.48 MPa from eq 2.17: 1.58e-2 * 4.48 + 0.123 MPa/V.
  EXPECT_TRUE(IsNearRelative(g.DcGain(), (1.58e-2 * 4.48 + 0.123) * 1e6, kRoundingTolerance, "K_p [Pa/V]"));
}

TEST(ThesisFiguresTest, CornerPlantsMatchEquations237And238) {
  const ValvePlant plant{ThesisPrimaryStage(), ThesisMainStage()};
  OperatingRange range{thesis::kLowCornerSupply_Pa,
                       thesis::kHighCornerSupply_Pa,
                       thesis::kLowCornerTemperature_degC,
                       thesis::kHighCornerTemperature_degC,
                       {},
                       {}};
  // Eq 2.28 is not valid at 36 degC (outside its tested range): the corners are refused...
  EXPECT_FALSE(CornerPlants(plant, range).has_value());
  // ...and given the K_T the printed corner gains imply, the plants are eqs 2.37-2.38.
  range.high_temperature_factor =
      thesis::ImpliedCornerTemperatureFactor(thesis::kHighCornerGain_m_per_V_s3, thesis::kHighCornerSupply_Pa);
  range.low_temperature_factor =
      thesis::ImpliedCornerTemperatureFactor(thesis::kLowCornerGain_m_per_V_s3, thesis::kLowCornerSupply_Pa);
  const Expected<std::vector<CornerPlant>> corners = CornerPlants(plant, range);
  ASSERT_TRUE(corners.has_value()) << corners.error().message;
  ASSERT_EQ(corners->size(), 2u);
  const double gains[] = {thesis::kHighCornerGain_m_per_V_s3, thesis::kLowCornerGain_m_per_V_s3};
  for (std::size_t c = 0; c < 2; ++c) {
    const CornerPlant& corner = (*corners)[c];
    ASSERT_EQ(corner.g.numerator.size(), 1u);
    EXPECT_TRUE(IsNearRelative(corner.g.numerator[0], gains[c], kCornerTolerance, corner.name + " gain"));
    ASSERT_EQ(corner.g.denominator.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_TRUE(IsNearRelative(corner.g.denominator[i], thesis::kCornerDenominator[i], kCornerTolerance,
                                 corner.name + " denominator s^" + std::to_string(3 - i)));
    }
  }
  // The implied K_T at 36 degC exceeds 1 although eq 2.28 is said to give 0..1: the thesis's
  // corner gains do not follow from its own K_T (digest).
  EXPECT_GT(*range.high_temperature_factor, 1.0);
}

}  // namespace
}  // namespace valvemap

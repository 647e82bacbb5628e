#include "kinematics/arm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kDeg = M_PI / 180.0;

// A plausible laboratory arm (the thesis prints no lengths): 0.35 m base offset, 0.30 m to D,
// 0.05 m offset of the rod eye; the thesis's range -18.5 .. 28.75 deg.
ArmGeometry TestArm() { return ArmGeometry{0.35, 0.30, 0.05, -18.5 * kDeg, 28.75 * kDeg}; }

// Closed forms are evaluated in double: agreement to 1e-12 m is rounding, not modelling.
constexpr double kRoundingLength_m = 1e-12;

TEST(ArmKinematics, Eq411EqualsTheDistanceBetweenThePins) {
  const ArmGeometry g = TestArm();
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad; theta += 0.5 * kDeg) {
    const double theta_star = ThetaStarFromTheta(g, theta);
    const double l_bc = CombinedLinkLength<double>(g);
    // Law of cosines in triangle ABC, angle at C = 90 deg + theta*.
    const double expected = std::sqrt(l_bc * l_bc + g.l_ca_m * g.l_ca_m + 2.0 * l_bc * g.l_ca_m * std::sin(theta_star));
    EXPECT_TRUE(IsNearAbsolute(CylinderLengthFromAngle(g, theta), expected, kRoundingLength_m, "l_AB [m]"));
  }
}

TEST(ArmKinematics, AngleFromLengthInvertsEq411) {
  const ArmGeometry g = TestArm();
  constexpr double kRoundTrip_rad = 1e-9;  // acos near its ends loses about half the digits
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad; theta += 1.0 * kDeg) {
    EXPECT_TRUE(IsNearAbsolute(AngleFromCylinderLength(g, CylinderLengthFromAngle(g, theta)), theta, kRoundTrip_rad,
                               "theta [rad]"));
  }
}

TEST(ArmKinematics, Eq417IsTheDerivativeOfEq411) {
  const ArmGeometry g = TestArm();
  // Central difference with h = 1e-6 rad: truncation ~h^2 * l''' ~ 1e-13, rounding ~1e-16/h.
  constexpr double kStep_rad = 1e-6;
  constexpr double kDifferenceError = 1e-8;  // relative
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad; theta += 2.0 * kDeg) {
    const double numeric =
        (CylinderLengthFromAngle(g, theta + kStep_rad) - CylinderLengthFromAngle(g, theta - kStep_rad)) /
        (2.0 * kStep_rad);
    EXPECT_TRUE(IsNearRelative(CylinderLengthPerAngle(g, theta), numeric, kDifferenceError, "dl_AB/dtheta [m/rad]"));
  }
}

TEST(ArmKinematics, LawOfSinesFormEq420AgreesWithEq417) {
  const ArmGeometry g = TestArm();
  constexpr double kRate_rad_per_s = 0.3;  // the thesis's fastest constant-velocity test
  constexpr double kRounding = 1e-12;      // relative
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad; theta += 2.0 * kDeg) {
    EXPECT_TRUE(IsNearRelative(CylinderVelocityFromAngularVelocity(g, theta, kRate_rad_per_s),
                               kRate_rad_per_s * CylinderLengthPerAngle(g, theta), kRounding, "l_AB' [m/s]"));
  }
}

TEST(ArmKinematics, ValidateNamesTheBadField) {
  ArmGeometry g = TestArm();
  g.l_dc_m = -1.0;
  const Expected<void> result = g.Validate();
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "arm geometry: l_dc_m must be a positive length in m, got -1.000000");
  EXPECT_TRUE(TestArm().Validate().has_value());
}

}  // namespace
}  // namespace valvemap

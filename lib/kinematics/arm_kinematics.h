// Kinematics of the single-link laboratory arm (thesis Ch. 4, eqs 4.1-4.21), templated on the
// scalar so that double code, Ceres Jets and the tests share one source. SI: lengths in m,
// angles in rad, velocities in m/s and rad/s.
//
// Geometry (Figs 4.1-4.4). C is the boom pivot, A the cylinder's base pivot, fixed at l_CA
// below C (eq 4.4: r_CA = -l_CA j). The arm line runs from C through D (|r_DC| = l_DC); the
// cylinder rod eye B is offset from D by |r_BD| = l_BD, perpendicular to the arm, below it.
// theta is the arm angle (0 horizontal, up positive, -18.5 deg <= theta <= 28.75 deg);
// theta* is the angle of the combined vector r_BC (eq 4.2); alpha the cylinder's angle
// (eq 4.10); l_AB the pin-to-pin length of the cylinder (eq 4.11).
//
// The thesis prints no link lengths (figure only): they are parameters. The C runtime has its
// own version of these equations, held to this one by golden vectors.
#pragma once

#include <cmath>

#include "base/error.h"

namespace valvemap {

// Link lengths [m] and the arm's range of motion [rad] (Sec. 4: -18.5 deg .. 28.75 deg).
struct ArmGeometry {
  double l_ca_m = 0.0;  // |r_CA|: pivot C to cylinder base A (vertical)
  double l_dc_m = 0.0;  // |r_DC|: along the arm from C to D
  double l_bd_m = 0.0;  // |r_BD|: perpendicular offset from D to the rod eye B
  double theta_min_rad = 0.0;
  double theta_max_rad = 0.0;

  // kBadInput error naming the field when a length is not positive or the range is empty or
  // leaves the region where eq 4.11 holds (cos theta* > 0).
  Expected<void> Validate() const;
};

// |r_BC| = sqrt(l_BD^2 + l_DC^2) (eq 4.1, the combined link).
template <typename T>
T CombinedLinkLength(const ArmGeometry& g) {
  using std::sqrt;
  return T(sqrt(g.l_bd_m * g.l_bd_m + g.l_dc_m * g.l_dc_m));
}

// theta* = theta - atan(|r_BD| / |r_DC|) (eq 4.2 solved for theta*).
template <typename T>
T ThetaStarFromTheta(const ArmGeometry& g, const T& theta_rad) {
  using std::atan;
  return theta_rad - T(atan(g.l_bd_m / g.l_dc_m));
}

// The triangle ABC of Fig. 4.4 in its own parameters, templated on the scalar throughout so
// that a fit can differentiate with respect to the lengths (kinematics/arm_fit.h): l_BC, l_AC
// [m] and theta* [rad].

// alpha = atan((l_BC sin theta* + l_AC) / (l_BC cos theta*)) (eq 4.10). Precondition cos theta* > 0.
template <typename T>
T CylinderAngle(const T& l_bc_m, const T& l_ac_m, const T& theta_star_rad) {
  using std::atan;
  using std::cos;
  using std::sin;
  return atan((l_bc_m * sin(theta_star_rad) + l_ac_m) / (l_bc_m * cos(theta_star_rad)));
}

// l_AB(theta*) = l_BC cos theta* / cos(alpha) (eq 4.11) [m].
template <typename T>
T CylinderLength(const T& l_bc_m, const T& l_ac_m, const T& theta_star_rad) {
  using std::cos;
  return l_bc_m * cos(theta_star_rad) / cos(CylinderAngle(l_bc_m, l_ac_m, theta_star_rad));
}

// d l_AB / d theta = l_BC sin(alpha - theta*) (eq 4.17) [m/rad]: the cylinder's moment arm
// about C, so that l_AB' = theta' * this and the arm torque is the cylinder force times it.
template <typename T>
T CylinderLengthPerAngle(const T& l_bc_m, const T& l_ac_m, const T& theta_star_rad) {
  using std::sin;
  return l_bc_m * sin(CylinderAngle(l_bc_m, l_ac_m, theta_star_rad) - theta_star_rad);
}

// Actuator velocity from the arm's angular velocity, l_AB' = theta' l_BC sin(alpha - theta*)
// (eq 4.17). Eq 4.21 is the same with alpha eliminated by the law of sines (eq 4.20); as printed
// it puts sin(pi/2 + theta*) in the denominator of the arcsine, a typo against eq 4.20, which is
// what is used here: alpha = pi/2 - asin(l_BC sin(pi/2 + theta*) / l_AB) (eqs 4.18-4.20).
template <typename T>
T CylinderVelocity(const T& l_bc_m, const T& l_ac_m, const T& theta_star_rad, const T& theta_dot_rad_per_s) {
  using std::asin;
  using std::sin;
  const T l_ab = CylinderLength(l_bc_m, l_ac_m, theta_star_rad);
  const T alpha_star = asin(l_bc_m / l_ab * sin(T(M_PI / 2) + theta_star_rad));  // eq 4.20
  const T alpha = T(M_PI / 2) - alpha_star;                                      // eq 4.18
  return theta_dot_rad_per_s * l_bc_m * sin(alpha - theta_star_rad);             // eq 4.17
}

// The same for an ArmGeometry (l_BC from eq 4.1, l_AC = l_CA, theta* from eq 4.2).
template <typename T>
T CylinderAngle(const ArmGeometry& g, const T& theta_star_rad) {
  return CylinderAngle(CombinedLinkLength<T>(g), T(g.l_ca_m), theta_star_rad);
}
template <typename T>
T CylinderLengthFromThetaStar(const ArmGeometry& g, const T& theta_star_rad) {
  return CylinderLength(CombinedLinkLength<T>(g), T(g.l_ca_m), theta_star_rad);
}
template <typename T>
T CylinderLengthFromAngle(const ArmGeometry& g, const T& theta_rad) {
  return CylinderLengthFromThetaStar(g, ThetaStarFromTheta(g, theta_rad));
}
template <typename T>
T CylinderLengthPerAngle(const ArmGeometry& g, const T& theta_rad) {
  return CylinderLengthPerAngle(CombinedLinkLength<T>(g), T(g.l_ca_m), ThetaStarFromTheta(g, theta_rad));
}
template <typename T>
T CylinderVelocityFromAngularVelocity(const ArmGeometry& g, const T& theta_rad, const T& theta_dot_rad_per_s) {
  return CylinderVelocity(CombinedLinkLength<T>(g), T(g.l_ca_m), ThetaStarFromTheta(g, theta_rad), theta_dot_rad_per_s);
}

// Inverse of eq 4.11: theta* [rad] at cylinder length l_AB [m], from the law of cosines in
// triangle ABC (the angle at C between r_CA and r_CB is pi/2 + theta*). Precondition: l_AB
// between |l_BC - l_AC| and l_BC + l_AC.
template <typename T>
T ThetaStarFromCylinderLength(const T& l_bc_m, const T& l_ac_m, const T& l_ab_m) {
  using std::acos;
  const T angle_at_c = acos((l_bc_m * l_bc_m + l_ac_m * l_ac_m - l_ab_m * l_ab_m) / (T(2) * l_bc_m * l_ac_m));
  return angle_at_c - T(M_PI / 2);
}

// The arm angle theta [rad] at cylinder length l_AB [m] (eqs 4.2, 4.11 inverted).
template <typename T>
T AngleFromCylinderLength(const ArmGeometry& g, const T& l_ab_m) {
  using std::atan;
  return ThetaStarFromCylinderLength(CombinedLinkLength<T>(g), T(g.l_ca_m), l_ab_m) + T(atan(g.l_bd_m / g.l_dc_m));
}

}  // namespace valvemap

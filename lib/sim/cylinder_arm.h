// The load: a double-acting cylinder (cap side A, rod side B) driving the single-link arm of
// Ch. 4 against gravity. SI: m, rad, Pa, m^3/s, N, N m, kg m^2.
//
//   I theta'' = (p_A A_A - p_B A_B - F_f(y')) dl_AB/dtheta - m g r_cm cos(theta) - b theta'
//   p_A' = beta / V_A(y) (q_in,A - A_A y'),   p_B' = beta / V_B(y) (q_in,B + A_B y')
// with y = l_AB(theta) - l_AB(theta_min) the cylinder's extension, dl_AB/dtheta from eq 4.17,
// F_f = viscous y' + coulomb tanh(y' / v_c), end stops at the arm's range (inelastic), and the
// chamber flows q_in from the lines' cylinder ends (p = c2 + Z q2, q_in = -q2).
// The cylinder's length comes from the pivot positions (vector geometry below), not from
// eq 4.11, so that a test can hold the kinematics library to the simulated geometry.
// Integration: semi-implicit Euler (velocity, then position, then the chamber pressures
// implicitly in their line coupling, which is linear in p: exact backward Euler).
#pragma once

#include <Eigen/Dense>

#include "sim/rig.h"

namespace valvemap::sim {

// Pivot positions with C at the origin, x horizontal, y up (Fig. 4.3): A = (0, -l_CA);
// B = l_DC (cos theta, sin theta) + l_BD (sin theta, -cos theta).
Eigen::Vector2d BasePivotPosition(const ArmGeometry& geometry);
Eigen::Vector2d RodEyePosition(const ArmGeometry& geometry, double theta_rad);
// |B - A| [m].
double PinDistance(const ArmGeometry& geometry, double theta_rad);

class CylinderArm {
 public:
  // Starts at rest at `theta_rad` with the chambers at `cap_Pa` (A) and `rod_Pa` (B).
  CylinderArm(const Rig& rig, double theta_rad, double cap_Pa, double rod_Pa);

  // Cap pressure [Pa] that holds the arm still at `theta_rad` against gravity with the rod side
  // at `rod_Pa` (static balance of the torque equation, no friction).
  static double HoldingCapPressure(const Rig& rig, double theta_rad, double rod_Pa);

  // Advances one step of `step_s` given the lines' cylinder-end characteristics c2 [Pa] and
  // impedance Z. Afterwards chamber_a_Pa() etc. hold the new state.
  void Step(double wave_a_Pa, double wave_b_Pa, double impedance_Pa_s_per_m3, double step_s);

  double theta_rad() const { return theta_; }
  double theta_rate_rad_per_s() const { return omega_; }
  double extension_m() const { return PinDistance(arm_.geometry, theta_) - retracted_length_m_; }
  double extension_rate_m_per_s() const { return extension_rate_; }
  double chamber_a_Pa() const { return p_a_; }
  double chamber_b_Pa() const { return p_b_; }
  double cap_area_m2() const { return cap_area_; }
  double rod_side_area_m2() const { return rod_area_; }
  double stroke_m() const { return stroke_m_; }

 private:
  ArmParameters arm_;
  CylinderParameters cylinder_;
  double bulk_modulus_Pa_ = 0.0;
  double cap_area_ = 0.0;
  double rod_area_ = 0.0;
  double retracted_length_m_ = 0.0;
  double stroke_m_ = 0.0;
  double theta_ = 0.0;
  double omega_ = 0.0;
  double extension_rate_ = 0.0;
  double p_a_ = 0.0;
  double p_b_ = 0.0;
};

}  // namespace valvemap::sim

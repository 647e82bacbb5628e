// The two-stage valve's dynamics: command voltage -> primary-stage differential pressure dP ->
// main-stage spool position x (thesis Ch. 2). SI: V, Pa, m, m/s, degC.
//
//   tau_p dP' + dP = K_p(Ps) K_T(T) V_eff       K_p = a Ps + b (eqs 2.17, 2.19, 2.28)
//   m x'' + beta* x' + k x = A_p dP - F_f        (eq 2.34)
//
// V_eff is the command clamped to +-saturation_V and passed through a play operator of half
// width h (hysteresis: the loop of a ramp up and down is 2 h K_p wide). F_f is friction:
// a spool at rest stays at rest while |A_p dP - k x| <= stiction; moving, it feels coulomb
// against its velocity. |x| <= travel limit.
//
// The linear part (poles -1/tau_p, about -8.4e4 and -0.2 rad/s: stiff) is integrated EXACTLY:
// with V_eff and F_f constant over a step (zero-order hold), z = [dP, x, x'] advances by
// z+ = Phi z + Gamma [w, F_f], Phi = e^{A h}, Gamma = int_0^h e^{A s} ds B, computed once with
// Eigen's matrix exponential of the augmented matrix [[A, B], [0, 0]] h. A velocity reversal
// inside a step is treated as a stop (the spool sticks if the force is under the threshold).
#pragma once

#include <Eigen/Dense>

#include "sim/rig.h"

namespace valvemap::sim {

// K_T(T): the thesis's eq 2.28 on its rising branch, extended to the whole temperature axis
// (the printed parabola is only a fitted shape; digest: never extrapolate it):
//   T below the lower root (~28.45 degC)        0 (no response below ~28 degC, Fig. 2.23)
//   lower root .. vertex (31.5 degC)            eq 2.28 (covers the fitted 28.6-30.2 degC)
//   vertex .. full_gain_temperature_degC         linear up to 1
//   from full_gain_temperature_degC (38 degC)   1 (eq 2.17 was measured there, Sec. 2.2.2.1)
// Precondition (Rig::Validate): c2 < 0, real roots, vertex below full_gain_temperature_degC.
double TemperatureGainFactor(const PrimaryStageParameters& primary, double temperature_degC);

// K_p(Ps) = a Ps + b [Pa/V] (eq 2.17).
double PrimaryGain(const PrimaryStageParameters& primary, double supply_Pa);

class ValveStages {
 public:
  // `step_s`: the fixed integration step the exact discretisation is made for.
  ValveStages(const PrimaryStageParameters& primary, const MainStageParameters& main, double step_s);

  // Advances one step with the command held: voltage [V], supply [Pa], temperature [degC].
  void Step(double command_V, double supply_Pa, double temperature_degC);

  double pilot_pressure_Pa() const { return z_(0); }  // dP
  double spool_m() const { return z_(1); }
  double spool_velocity_m_per_s() const { return z_(2); }
  double effective_command_V() const { return play_V_; }

 private:
  PrimaryStageParameters primary_;
  MainStageParameters main_;
  Eigen::Matrix3d phi_;
  Eigen::Matrix<double, 3, 2> gamma_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  double play_V_ = 0.0;
  bool stuck_ = true;
};

}  // namespace valvemap::sim

#include "sim/valve_stages.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace valvemap::sim {

double TemperatureGainFactor(const PrimaryStageParameters& p, double t) {
  const double c2 = p.temperature_c2_per_degC2, c1 = p.temperature_c1_per_degC, c0 = p.temperature_c0;
  const double vertex = -c1 / (2.0 * c2);
  const double lower_root = vertex + std::sqrt(c1 * c1 - 4.0 * c2 * c0) / (2.0 * c2);  // c2 < 0
  const double polynomial = (c2 * t + c1) * t + c0;                                    // eq 2.28
  if (t <= lower_root) return 0.0;
  if (t <= vertex) return polynomial;
  if (t >= p.full_gain_temperature_degC) return 1.0;
  const double at_vertex = (c2 * vertex + c1) * vertex + c0;
  return at_vertex + (1.0 - at_vertex) * (t - vertex) / (p.full_gain_temperature_degC - vertex);
}

double PrimaryGain(const PrimaryStageParameters& p, double supply_Pa) {
  return p.gain_slope_per_V * supply_Pa + p.gain_offset_Pa_per_V;  // eq 2.17
}

ValveStages::ValveStages(const PrimaryStageParameters& primary, const MainStageParameters& main, double step_s)
    : primary_(primary), main_(main) {
  // Continuous model, state [dP, x, x'], inputs [w = K_p K_T V_eff (Pa), F_f (N)].
  Eigen::Matrix<double, 5, 5> augmented = Eigen::Matrix<double, 5, 5>::Zero();
  const double m = main.mass_kg;
  augmented(0, 0) = -1.0 / primary.time_constant_s;
  augmented(0, 3) = 1.0 / primary.time_constant_s;
  augmented(1, 2) = 1.0;
  augmented(2, 0) = main.pilot_area_m2 / m;
  augmented(2, 1) = -main.spring_N_per_m / m;
  augmented(2, 2) = -main.damping_Ns_per_m / m;
  augmented(2, 4) = -1.0 / m;
  const Eigen::Matrix<double, 5, 5> exact = (augmented * step_s).exp();
  phi_ = exact.topLeftCorner<3, 3>();
  gamma_ = exact.topRightCorner<3, 2>();
}

void ValveStages::Step(double command_V, double supply_Pa, double temperature_degC) {
  const double saturated = std::clamp(command_V, -primary_.saturation_V, primary_.saturation_V);
  const double h = primary_.hysteresis_half_width_V;
  play_V_ = std::clamp(play_V_, saturated - h, saturated + h);
  const double w = PrimaryGain(primary_, supply_Pa) * TemperatureGainFactor(primary_, temperature_degC) * play_V_;

  const double limit = main_.travel_limit_m;
  const auto net_force = [&](const Eigen::Vector3d& z) {
    return main_.pilot_area_m2 * z(0) - main_.spring_N_per_m * z(1);
  };
  // At rest (or on a travel stop pushed outward) the spool holds while the force is below
  // the break-away threshold; only dP evolves.
  const double force = net_force(z_);
  const bool pushed_into_stop = std::abs(z_(1)) >= limit && force * z_(1) > 0.0;
  if (stuck_ && (std::abs(force) <= main_.stiction_N || pushed_into_stop)) {
    z_(0) = phi_(0, 0) * z_(0) + gamma_(0, 0) * w;
    return;
  }
  const double direction = stuck_ ? (force > 0.0 ? 1.0 : -1.0) : (z_(2) > 0.0 ? 1.0 : -1.0);
  const Eigen::Vector3d next = phi_ * z_ + gamma_ * Eigen::Vector2d(w, main_.coulomb_N * direction);
  stuck_ = false;
  z_ = next;
  if (z_(2) * direction <= 0.0 && std::abs(net_force(z_)) <= main_.stiction_N) {
    z_(2) = 0.0;  // reversed or stopped inside the step: sticks
    stuck_ = true;
  }
  if (std::abs(z_(1)) >= limit) {
    z_(1) = std::copysign(limit, z_(1));
    z_(2) = 0.0;
    stuck_ = true;
  }
}

}  // namespace valvemap::sim

#include "sim/cylinder_arm.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kinematics/arm_kinematics.h"

namespace valvemap::sim {
namespace {
constexpr double kGravity_m_per_s2 = 9.80665;
}  // namespace

Eigen::Vector2d BasePivotPosition(const ArmGeometry& g) { return {0.0, -g.l_ca_m}; }

Eigen::Vector2d RodEyePosition(const ArmGeometry& g, double theta) {
  const Eigen::Vector2d along(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d below(std::sin(theta), -std::cos(theta));
  return g.l_dc_m * along + g.l_bd_m * below;
}

double PinDistance(const ArmGeometry& g, double theta) {
  return (RodEyePosition(g, theta) - BasePivotPosition(g)).norm();
}

namespace {
struct Areas {
  double cap_m2, rod_side_m2;
};
Areas CylinderAreas(const CylinderParameters& c) {
  const double cap = std::numbers::pi * c.bore_m * c.bore_m / 4.0;
  return {cap, cap - std::numbers::pi * c.rod_m * c.rod_m / 4.0};
}
}  // namespace

double CylinderArm::HoldingCapPressure(const Rig& rig, double theta_rad, double rod_Pa) {
  const Areas areas = CylinderAreas(rig.cylinder);
  const double gravity_torque = rig.arm.mass_kg * kGravity_m_per_s2 * rig.arm.center_of_mass_m * std::cos(theta_rad);
  const double force = gravity_torque / CylinderLengthPerAngle(rig.arm.geometry, theta_rad);
  return (force + rod_Pa * areas.rod_side_m2) / areas.cap_m2;
}

CylinderArm::CylinderArm(const Rig& rig, double theta_rad, double cap_Pa, double rod_Pa)
    : arm_(rig.arm),
      cylinder_(rig.cylinder),
      bulk_modulus_Pa_(rig.fluid.bulk_modulus_Pa),
      theta_(theta_rad),
      p_a_(cap_Pa),
      p_b_(rod_Pa) {
  const Areas areas = CylinderAreas(cylinder_);
  cap_area_ = areas.cap_m2;
  rod_area_ = areas.rod_side_m2;
  retracted_length_m_ = PinDistance(arm_.geometry, arm_.geometry.theta_min_rad);
  stroke_m_ = PinDistance(arm_.geometry, arm_.geometry.theta_max_rad) - retracted_length_m_;
}

void CylinderArm::Step(double wave_a_Pa, double wave_b_Pa, double z, double dt) {
  const ArmGeometry& g = arm_.geometry;
  const double moment_arm = CylinderLengthPerAngle(g, theta_);  // eq 4.17 [m/rad]
  const double rate = moment_arm * omega_;
  const double friction =
      cylinder_.viscous_Ns_per_m * rate + cylinder_.coulomb_N * std::tanh(rate / cylinder_.coulomb_velocity_m_per_s);
  const double cylinder_force = p_a_ * cap_area_ - p_b_ * rod_area_ - friction;
  const double torque = cylinder_force * moment_arm -
                        arm_.mass_kg * kGravity_m_per_s2 * arm_.center_of_mass_m * std::cos(theta_) -
                        arm_.viscous_Nms_per_rad * omega_;
  omega_ += dt * torque / arm_.inertia_kg_m2;
  theta_ += dt * omega_;
  if (theta_ <= g.theta_min_rad) {
    theta_ = g.theta_min_rad;
    omega_ = std::max(omega_, 0.0);
  } else if (theta_ >= g.theta_max_rad) {
    theta_ = g.theta_max_rad;
    omega_ = std::min(omega_, 0.0);
  }
  extension_rate_ = CylinderLengthPerAngle(g, theta_) * omega_;

  // p' = beta / V ((c2 - p) / Z -/+ A y'), backward Euler in p (linear: exact solve).
  const double y = extension_m();
  const double volume_a = cylinder_.dead_volume_m3 + cap_area_ * y;
  const double volume_b = cylinder_.dead_volume_m3 + rod_area_ * (stroke_m_ - y);
  const double ga = dt * bulk_modulus_Pa_ / volume_a, gb = dt * bulk_modulus_Pa_ / volume_b;
  p_a_ = (p_a_ + ga * (wave_a_Pa / z - cap_area_ * extension_rate_)) / (1.0 + ga / z);
  p_b_ = (p_b_ + gb * (wave_b_Pa / z + rod_area_ * extension_rate_)) / (1.0 + gb / z);
}

}  // namespace valvemap::sim

#include "kinematics/arm_kinematics.h"

#include <cmath>
#include <string>

namespace valvemap {

Expected<void> ArmGeometry::Validate() const {
  const auto positive = [](double value, const char* name) -> Expected<void> {
    if (!(std::isfinite(value) && value > 0.0)) {
      return BadInput(std::string("arm geometry: ") + name + " must be a positive length in m, got " +
                      std::to_string(value));
    }
    return {};
  };
  if (auto ok = positive(l_ca_m, "l_ca_m"); !ok) return ok;
  if (auto ok = positive(l_dc_m, "l_dc_m"); !ok) return ok;
  if (auto ok = positive(l_bd_m, "l_bd_m"); !ok) return ok;
  if (!(theta_min_rad < theta_max_rad)) {
    return BadInput("arm geometry: theta_min_rad must be below theta_max_rad");
  }
  // Eq 4.11 divides by cos theta* and cos alpha: both must stay positive over the range.
  const double offset = std::atan(l_bd_m / l_dc_m);
  if (std::cos(theta_min_rad - offset) <= 0.0 || std::cos(theta_max_rad - offset) <= 0.0) {
    return BadInput("arm geometry: the range of motion must keep |theta*| below 90 deg (eq 4.11)");
  }
  return {};
}

}  // namespace valvemap

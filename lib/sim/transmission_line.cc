#include "sim/transmission_line.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace valvemap::sim {

TransmissionLine::TransmissionLine(const LineParameters& line, const FluidParameters& fluid, double step_s,
                                   double initial_Pa) {
  const double area = std::numbers::pi * line.inner_diameter_m * line.inner_diameter_m / 4.0;
  impedance_ = fluid.density_kg_per_m3 * line.wave_speed_m_per_s / area;
  const auto steps =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(line.length_m / line.wave_speed_m_per_s / step_s)));
  delay_s_ = static_cast<double>(steps) * step_s;
  to_valve_.assign(steps, initial_Pa);
  to_cylinder_.assign(steps, initial_Pa);
}

void TransmissionLine::Advance(double p1_Pa, double q1_m3_per_s, double p2_Pa, double q2_m3_per_s) {
  // What leaves one end now arrives at the other after the delay (slot head_ is read again
  // when the ring has gone round once, i.e. `steps` steps later).
  to_valve_[head_] = p2_Pa + impedance_ * q2_m3_per_s;
  to_cylinder_[head_] = p1_Pa + impedance_ * q1_m3_per_s;
  head_ = (head_ + 1) % to_valve_.size();
}

}  // namespace valvemap::sim

// A hydraulic hose as a lossless transmission line (method of characteristics, the
// transmission-line element of Krus et al. and Hopsan). With q1 the flow into the line at end 1
// (valve) and q2 the flow into it at end 2 (cylinder), delay T = length / c and characteristic
// impedance Z = rho c / area:
//   p1(t) = c1(t) + Z q1(t),  c1(t) = p2(t - T) + Z q2(t - T)
//   p2(t) = c2(t) + Z q2(t),  c2(t) = p1(t - T) + Z q1(t - T)
// The delay is the line transmission delay the thesis sees between the flow estimated at the
// valve and the flow measured at the cylinder (Sec. 3.3.2). It also decouples the two ends, so
// each is solved on its own every step. SI: Pa, m^3/s, s.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/rig.h"

namespace valvemap::sim {

class TransmissionLine {
 public:
  // `step_s` is the integration step: the delay is rounded to a whole number (>= 1) of steps.
  // The line starts at rest at `initial_Pa`.
  TransmissionLine(const LineParameters& line, const FluidParameters& fluid, double step_s, double initial_Pa);

  double impedance_Pa_s_per_m3() const { return impedance_; }
  double delay_s() const { return delay_s_; }

  // Characteristics for the current step.
  double valve_end_wave_Pa() const { return to_valve_[head_]; }        // c1
  double cylinder_end_wave_Pa() const { return to_cylinder_[head_]; }  // c2

  // Stores this step's end states (p1, q1 at the valve; p2, q2 at the cylinder) and advances.
  void Advance(double p1_Pa, double q1_m3_per_s, double p2_Pa, double q2_m3_per_s);

 private:
  double impedance_ = 0.0;
  double delay_s_ = 0.0;
  std::vector<double> to_valve_;  // ring buffers of p + Z q sent from the far end
  std::vector<double> to_cylinder_;
  std::size_t head_ = 0;
};

}  // namespace valvemap::sim

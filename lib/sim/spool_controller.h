// Controllers the rig's own procedures plug in (rig_simulator.h Controller): a PI loop holding
// the spool at a reference (the fixed-spool tests, Secs. 3.2.1 and 3.2.3) and the linear PID
// position loop of the flow-estimator test (Fig. 3.24, Sec. 3.3.2) around it.
#pragma once

#include <functional>

#include "sim/rig_simulator.h"

namespace valvemap::sim {

struct SpoolLoopGains {
  double proportional_V_per_m = 1e4;  // the thesis's P = 10000 (Sec. 2.3)
  double integral_V_per_m_s = 1e5;    // zero at 10 rad/s: removes the type-0 offset
  double command_limit_V = 3.0;       // the primary stage's linear range
};

// V = P e + I int e, e = reference(t) - measured spool, clamped to +-limit (the integrator
// stops while clamped: no wind-up). `period_s` is the control period.
Controller MakeSpoolPositionController(std::function<double(double t_s)> spool_reference_m, const SpoolLoopGains& gains,
                                       double period_s);

struct CylinderLoopGains {
  double proportional_per_s = 0.0;  // spool reference per position error [m/m]
  double integral_per_s = 0.0;      // [m/(m s)]
  double spool_limit_m = 0.0;       // |spool reference| <= this
  double deadband_m = 0.0;          // added to the spool reference in the direction of motion (smoothly)
};

// Cylinder position loop (LVDT on the cylinder) commanding the spool loop.
Controller MakeCylinderPositionController(std::function<double(double t_s)> cylinder_reference_m,
                                          const CylinderLoopGains& cylinder, const SpoolLoopGains& spool,
                                          double period_s);

}  // namespace valvemap::sim

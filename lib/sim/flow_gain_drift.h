// A valve whose flow law drifts in service (thesis future work 3: wear, leakage, oil
// temperature): the flow-gain factor of the simulated orifices (SpoolFlowLaw::SetFlowGain) as a
// function of the time since the drift started, a linear ramp of `change` over `ramp_s`, held
// after it. change = 0 (the default) is no drift.
#pragma once

#include <algorithm>

namespace valvemap::sim {

struct FlowGainDrift {
  double change = 0.0;   // relative change of the flow gain at the end of the ramp (-0.1: -10 %)
  double ramp_s = 60.0;  // how long the ramp takes [s], > 0

  // The factor g(t) = 1 + change min(t / ramp_s, 1) at t_s >= 0 [s] (1 before the start).
  double Factor(double t_s) const { return 1.0 + change * std::clamp(t_s / ramp_s, 0.0, 1.0); }
};

}  // namespace valvemap::sim

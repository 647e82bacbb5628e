// Bench-like static-flow recordings of a law outside eq 3.8: the rig simulator's spool flow law
// (lib/sim/spool_flow_law.h) through one notch, with the discharge coefficient's laminar-turbulent
// transition Cd = Cd_inf tanh(2 lambda / lambda_crit) and leakage through the radial clearance.
//
// The data set reproduces a degenerate optimum of eq 3.8 (a fit stopping with "unidentifiable ...
// along +1.00 C2"): 13 spool positions 0.3..2.7 mm, 8 pressure drops 0.5..4 MPa (104 steady
// windows of 4 s at 50 Hz), 1.5 % meter noise with rare spikes, seed 4. The notch runs past the
// recorded travel (notch end 3 mm, no full edge), lambda_crit = 15000 keeps the small openings
// laminar over much of the pressure range and a 6 um clearance adds leakage. Eq 3.8 then fits
// the data to 6.7 % mean %RSRE (the classical orifice: 33.3 %) only with a term that lives at
// one end of the travel: from the thesis start S0 the optimum has C3 = -3.06e4 1/m (C2 e^{C3 x}
// is half of C1 at 0.3 mm and 2e-7 of C2 at 0.5 mm), from the curve-fit route C3 = +5.8e3 1/m
// with C2 = -3e-20 (alive only at 2.7 mm). At both the singular value ratio of the scaled
// Jacobian is below 1e-7 (the huber loss ends degenerate too); at the better one, S0's, the weak
// direction is +1.00 C2: the fit stopped "unidentifiable ... along +1.00 C2" without a model
// before the resolution. Found by a scan over lambda_crit, clearance,
// positions and dP levels; of seeds 1..8 of this set, 2 and 5 are identifiable, the others
// degenerate along C2 or C3.
#pragma once

#include <string>

#include "orifice/test/synthetic_flow.h"
#include "sim/rig.h"
#include "sim/spool_flow_law.h"

namespace valvemap::testing {

struct SpoolLawBench {
  sim::Rig rig = Rig();
  SyntheticFlowOptions grid = Grid();

  static sim::Rig Rig() {
    sim::Rig rig = sim::DefaultRig();
    rig.metering_edge.notch_end_m = 3e-3;
    rig.metering_edge.critical_flow_number = 15000.0;
    rig.metering_edge.radial_clearance_m = 6e-6;
    return rig;
  }
  static SyntheticFlowOptions Grid() {
    SyntheticFlowOptions o;
    o.x_m.clear();
    o.dp_Pa.clear();
    for (int i = 0; i < 13; ++i) o.x_m.push_back(0.3e-3 + 0.2e-3 * i);
    for (int i = 0; i < 8; ++i) o.dp_Pa.push_back(0.5e6 + 0.5e6 * i);
    o.seed = 4;
    return o;
  }

  // The noise-free flow [m^3/s] at spool position x [m] and pressure drop dp [Pa].
  double TrueFlow(double x_m, double dp_Pa) const {
    return sim::SpoolFlowLaw(rig.metering_edge, rig.fluid).MeterInFlow(x_m, dp_Pa);
  }

  // The recording as CSV text (t [s], x [mm], dP [MPa], Q [L/min]).
  std::string Recording() const {
    return MakeRecordingOfLaw([&](double x, double dp) { return TrueFlow(x, dp); },
                              "static-flow (spool flow law: laminar-turbulent Cd, leakage)", grid, 4.0, 50.0);
  }
};

}  // namespace valvemap::testing

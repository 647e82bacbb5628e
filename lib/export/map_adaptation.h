// The online map update's parameters (runtime/map_update.h, runtime/steady_flow.h): what
// `valvemap export --adapt` writes into the generated header and `valvesim lffc --drift` runs
// the controller with. Defaults, and why:
//  - bound 0.2: C1, C2, C4, C5 stay within 20 % of the exported map (thesis future work 3
//    expects drift from wear, leakage and oil temperature of that order, not a new valve);
//  - forgetting 1 (none), covariance 1e-4 initially (the ratios C_i / C_i(exported) apart by
//    about 1 %), common drift 1e-4 per update (the ratios' common random walk, runtime/map_update.h;
//    with the update's unit measurement variance the common gain's time constant is about
//    1 / (sqrt(1e-4) Q / q_scale) updates: 0.2-1 s at 1 kHz for flows of 0.5-0.1 q_scale, so a
//    10 % drift a minute is followed closely, while one operating point cannot pull the four
//    terms apart), trace bound 1;
//    `valvesim lffc --drift` with forgetting 0.9995 and covariance 1 (a plain RLS) pulls the
//    demo's maps, whose terms nearly cancel, into their bounds (docs/adaptation.md);
//  - steadiness: opening and flow estimate within 5 % of their running means for 50 ms (the
//    spool loop settles in about 3 reference-model lags of 20 ms).
#pragma once

#include <string>

#include "base/error.h"
#include "runtime/runtime.h"

namespace valvemap {

struct MapAdaptationOptions {
  double bound = 0.2;                // largest relative excursion of C1, C2, C4, C5, (0, 1)
  double forgetting = 1.0;           // lambda, (0, 1]
  double covariance_initial = 1e-4;  // P0 = this x I, > 0
  double covariance_max = 1.0;       // bound on trace(P), >= 4 covariance_initial
  double common_drift = 1e-4;        // P += this 1 1' per update (common flow-gain random walk), >= 0
  double steady_window_s = 0.05;     // the steadiness gate's window [s], > 0
  double steady_tolerance = 0.05;    // ... and tolerance (fraction of the running means), (0, 1)

  // kUsage naming the flag of the first value out of its range.
  Expected<void> Validate() const;
  vm_map_update_config Config() const;
  vm_steady_flow_gate Gate() const;
};

// A fraction from "20%" (percent) or "0.2"; kUsage "FLAG: expected a fraction (0.2) or a
// percentage (20%), got \"TEXT\"" otherwise.
Expected<double> ParseFraction(const std::string& text, const std::string& flag);

}  // namespace valvemap

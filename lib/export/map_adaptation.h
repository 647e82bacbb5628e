// The online map update's parameters (runtime/map_update.h, runtime/steady_flow.h): what
// `valvemap export --adapt` writes into the generated header and `valvesim lffc --drift` runs
// the controller with. Defaults, and why:
//  - bound 0.2: C1, C2, C4, C5 stay within 20 % of the exported map (thesis future work 3
//    expects drift from wear, leakage and oil temperature of that order, not a new valve);
//  - forgetting 0.9995: a memory of 1 / (1 - lambda) = 2000 accepted updates, 2 s of steady
//    motion at the 1 kHz control rate, long against the flow estimate's noise, short against a
//    drift of 10 % a minute;
//  - covariance 1 initially (the scaled unknowns C_i / C_i(exported) are O(1)), trace bound 100;
//  - steadiness: opening and flow estimate within 5 % of their running means for 50 ms (the
//    spool loop settles in about 3 reference-model lags of 20 ms).
#pragma once

#include <string>

#include "base/error.h"
#include "runtime/runtime.h"

namespace valvemap {

struct MapAdaptationOptions {
  double bound = 0.2;               // largest relative excursion of C1, C2, C4, C5, (0, 1)
  double forgetting = 0.9995;       // lambda, (0, 1]
  double covariance_initial = 1.0;  // P0 = this x I, > 0
  double covariance_max = 100.0;    // bound on trace(P), >= 4 covariance_initial
  double steady_window_s = 0.05;    // the steadiness gate's window [s], > 0
  double steady_tolerance = 0.05;   // ... and tolerance (fraction of the running means), (0, 1)

  // kUsage naming the flag of the first value out of its range.
  Expected<void> Validate() const;
  vm_map_update_config Config() const;
  vm_steady_flow_gate Gate() const;
};

// A fraction from "20%" (percent) or "0.2"; kUsage "FLAG: expected a fraction (0.2) or a
// percentage (20%), got \"TEXT\"" otherwise.
Expected<double> ParseFraction(const std::string& text, const std::string& flag);

}  // namespace valvemap

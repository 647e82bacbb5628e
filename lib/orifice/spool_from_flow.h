// The inverse valve map for `valvemap invert`: the spool opening that gives a desired flow at a
// measured pressure drop (thesis eq 5.4). Solved by the runtime's vm_spool_from_flow
// (lib/runtime, the same code the controller runs), on [0, domain.x_max_m] of the model.
#pragma once

#include <cstdint>
#include <string>

#include "base/error.h"
#include "orifice/modified_orifice.h"

namespace valvemap {

struct SpoolFromFlow {
  double x_m = 0.0;               // opening on the model's branch (>= 0), m
  double spool_m = 0.0;           // signed spool position: -x_m on the negative branch
  double q_check_m3_per_s = 0.0;  // eq 3.8 at (x_m, dP): the flow the opening gives
  std::int32_t status = 0;        // vm_status flags (runtime/types.h), 0 = exact
  std::int32_t iterations = 0;
  std::string flags;  // the status flags by name, e.g. "clamped, out_of_zone"; empty if 0
};

// kBadInput for a non-finite or negative q, or dP <= 0 (message names the value and unit); the
// runtime's flags (clamped at the domain's largest opening, out of zone) are data in the result.
Expected<SpoolFromFlow> SolveSpoolFromFlow(const ModifiedOrifice& model, double q_m3_per_s, double dp_Pa);

}  // namespace valvemap

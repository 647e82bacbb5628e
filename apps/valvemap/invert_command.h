// valvemap invert MODEL --q Q --dp DP : the spool position for a desired flow at a pressure
// drop (thesis eq 5.4), solved by the runtime library's vm_spool_from_flow.
//
//   --q     desired flow, in --q-unit (default m^3/s; also L/min, gpm, ...)
//   --dp    pressure drop, in --dp-unit (default Pa; also MPa, bar, psi)
// Prints x [mm] and [m], the forward check Q(x, dP), iterations and the runtime's flags
// (clamped at the fitted domain's largest opening, out of zone); --json / -o a document
// (schema valvemap/inverse/1: x_m, spool_m, q_m3_per_s, dp_Pa, q_check_m3_per_s, status,
// flags, iterations, provenance).
// Exit codes: 0 ok (flags are warnings); 1 the desired flow is beyond the fitted domain's largest
// opening (clamped); 2 bad flag; 3 bad model or input value.
#pragma once

#include <iosfwd>
#include <string>

#include "common/cli.h"

namespace valvemap {

struct InvertCommandOptions {
  std::string model_path;
  double q = 0.0;
  double dp = 0.0;
  std::string q_unit = "m^3/s";
  std::string dp_unit = "Pa";
  cli::OutputOptions output;
};

int RunInvert(const InvertCommandOptions& options, std::ostream& out);

}  // namespace valvemap

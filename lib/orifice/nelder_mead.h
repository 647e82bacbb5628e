// The downhill simplex of the thesis (Sec. 3.2.3, Nelder and Mead), through NLopt's
// LN_NELDERMEAD with explicit stopping criteria: NLopt disables every criterion by default, so
// an unset run would stop only at the evaluation limit.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/summary.h"

namespace valvemap {

struct NelderMeadOptions {
  std::vector<double> initial_step;  // per coordinate, the initial simplex edge (eq 3.11); > 0
  std::vector<double> lower, upper;  // bounds; empty for none
  double xtol_abs = 1e-10;           // stop when every coordinate moves less than this
  double ftol_rel = 1e-15;           // stop when the value changes by less than this fraction
  int max_evaluations = 4000;        // hard limit

  // kUsage error naming the bad field, for a search over `dimension` coordinates.
  Expected<void> Validate(std::size_t dimension) const;
};

struct NelderMeadResult {
  std::vector<double> x;  // best point found
  // Converged: stopped by a tolerance; not_converged: by the evaluation limit; failed: NLopt
  // failed. Message: NLopt's result, e.g. "XTOL_REACHED", "MAXEVAL_REACHED"; iterations: the
  // objective evaluations; costs: the objective at the start and at x.
  Summary summary;
};

// Minimises `objective` from `start`; the kUsage error of options.Validate(start.size()) for
// invalid options. A non-finite objective value is treated as +infinity (the simplex moves away
// from it). Deterministic.
Expected<NelderMeadResult> MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& objective,
                                              std::vector<double> start, const NelderMeadOptions& options);

}  // namespace valvemap

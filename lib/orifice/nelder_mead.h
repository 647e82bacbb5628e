// The downhill simplex of the thesis (Sec. 3.2.3, Nelder and Mead), through NLopt's
// LN_NELDERMEAD with explicit stopping criteria: NLopt disables every criterion by default, so
// an unset run would stop only at the evaluation limit.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace valvemap {

struct NelderMeadOptions {
  std::vector<double> initial_step;  // per coordinate, the initial simplex edge (eq 3.11); > 0
  std::vector<double> lower, upper;  // bounds; empty for none
  double xtol_abs = 1e-10;           // stop when every coordinate moves less than this
  double ftol_rel = 1e-15;           // stop when the value changes by less than this fraction
  int max_evaluations = 4000;        // hard limit
};

struct NelderMeadResult {
  std::vector<double> x;    // best point found
  double value = 0.0;       // objective there
  int evaluations = 0;
  std::string termination;  // NLopt's result, e.g. "XTOL_REACHED", "MAXEVAL_REACHED"
  bool converged = false;   // stopped by a tolerance (not the evaluation limit or a failure)
};

// Minimises `objective` from `start`. A non-finite objective value is treated as +infinity
// (the simplex moves away from it). Deterministic.
NelderMeadResult MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& objective,
                                    std::vector<double> start, const NelderMeadOptions& options);

}  // namespace valvemap

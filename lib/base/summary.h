// The outcome of a numerical job (a fit, a design) as data, not an Error (STYLE.md, errors in
// three tiers; after Ceres' Solver::Summary): how it terminated, why, and where they apply the
// iterations and the cost. Every fit and the controller design carry one.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace valvemap {

enum class Termination {
  kConverged,              // a tolerance was met and the result passed its checks
  kNoConvergence,          // stopped by an iteration or evaluation limit, or the solver gave up
  kUnidentifiable,         // converged, but the data do not determine the parameters
  kNumericallyImpossible,  // the result exists but cannot be right (an unstable design loop)
  kFailed,                 // no result to speak of (no start gave a finite cost, ...)
};

// "converged" | "not_converged" | "unidentifiable" | "numerically_impossible" | "failed", the
// texts written in documents' status fields.
std::string ToString(Termination termination);
// The inverse of ToString; nullopt for any other text.
std::optional<Termination> TerminationFromString(std::string_view text);

struct Summary {
  Termination termination = Termination::kFailed;
  std::string message;  // one line: why, or the solver's own word on it; may be empty
  // Where the job iterates: solver iterations (or function evaluations for a derivative-free
  // search, see the job's header) and the cost at its start and end, in the job's own units
  // (each job's header says which; the orifice fit's are scaled and dimensionless).
  std::optional<int> iterations;
  std::optional<double> initial_cost, final_cost;

  // One line, e.g. "converged after 12 iterations, cost 3.1e-04 -> 2.0e-06: <message>"; the
  // parts that do not apply are left out.
  std::string BriefReport() const;
  // Whether the result is a converged solution the caller may use as such.
  bool IsSolutionUsable() const { return termination == Termination::kConverged; }
};

}  // namespace valvemap

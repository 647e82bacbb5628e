// Ceres' solver summary as the project's Summary (base/summary.h), for the fits that solve with
// Ceres (each links Ceres; this header is theirs only, hence inline).
#pragma once

#include <ceres/solver.h>

#include <algorithm>

#include "base/summary.h"

namespace valvemap {

// CONVERGENCE and USER_SUCCESS: converged; NO_CONVERGENCE: the iteration limit; FAILURE and
// USER_FAILURE: failed. Message: Ceres' own; iterations as Ceres' message counts them (its
// iteration records after the start's); costs Ceres' (half the sum of squared residuals).
inline Summary SummaryFromCeres(const ceres::Solver::Summary& ceres_summary) {
  Summary summary;
  switch (ceres_summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      summary.termination = Termination::kConverged;
      break;
    case ceres::NO_CONVERGENCE:
      summary.termination = Termination::kNoConvergence;
      break;
    case ceres::FAILURE:
    case ceres::USER_FAILURE:
      summary.termination = Termination::kFailed;
      break;
  }
  summary.message = ceres_summary.message;
  summary.iterations = std::max(0, static_cast<int>(ceres_summary.iterations.size()) - 1);
  summary.initial_cost = ceres_summary.initial_cost;
  summary.final_cost = ceres_summary.final_cost;
  return summary;
}

}  // namespace valvemap

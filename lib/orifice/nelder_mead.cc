#include "orifice/nelder_mead.h"

#include <nlopt.h>

#include <cmath>
#include <limits>
#include <optional>

#include "base/error.h"

namespace valvemap {
namespace {

struct Callback {
  const std::function<double(const std::vector<double>&)>* objective;
  std::vector<double> point;
  std::optional<double> first_value;  // the objective at the start (NLopt evaluates it first)
};

double Evaluate(unsigned n, const double* x, double* gradient, void* data) {
  VALVEMAP_CHECK(gradient == nullptr);  // derivative-free algorithm
  auto* callback = static_cast<Callback*>(data);
  callback->point.assign(x, x + n);
  const double value = (*callback->objective)(callback->point);
  if (!callback->first_value) callback->first_value = value;
  return std::isfinite(value) ? value : std::numeric_limits<double>::max();
}

}  // namespace

Expected<void> NelderMeadOptions::Validate(std::size_t dimension) const {
  if (initial_step.size() != dimension) return UsageError("initial_step: expected one step per coordinate");
  for (const double step : initial_step) {
    if (!(step > 0.0)) return UsageError("initial_step: expected positive steps");
  }
  if (!lower.empty() && lower.size() != dimension)
    return UsageError("lower: expected one bound per coordinate or none");
  if (!upper.empty() && upper.size() != dimension)
    return UsageError("upper: expected one bound per coordinate or none");
  if (!(xtol_abs >= 0.0) || !(ftol_rel >= 0.0)) return UsageError("xtol_abs, ftol_rel: expected tolerances >= 0");
  if (max_evaluations < 1) return UsageError("max_evaluations: expected at least 1");
  return {};
}

Expected<NelderMeadResult> MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& objective,
                                              std::vector<double> start, const NelderMeadOptions& options) {
  if (Expected<void> valid = options.Validate(start.size()); !valid) return std::unexpected(valid.error());
  const unsigned n = static_cast<unsigned>(start.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, n);
  Callback callback{&objective, {}, std::nullopt};
  nlopt_set_min_objective(opt, Evaluate, &callback);
  if (!options.lower.empty()) nlopt_set_lower_bounds(opt, options.lower.data());
  if (!options.upper.empty()) nlopt_set_upper_bounds(opt, options.upper.data());
  nlopt_set_initial_step(opt, options.initial_step.data());
  nlopt_set_xtol_abs1(opt, options.xtol_abs);
  nlopt_set_ftol_rel(opt, options.ftol_rel);
  nlopt_set_maxeval(opt, options.max_evaluations);
  NelderMeadResult result;
  double value = 0.0;
  const nlopt_result status = nlopt_optimize(opt, start.data(), &value);
  result.summary.iterations = nlopt_get_numevals(opt);
  nlopt_destroy(opt);
  result.x = std::move(start);
  result.summary.message = nlopt_result_to_string(status);
  if (status == NLOPT_XTOL_REACHED || status == NLOPT_FTOL_REACHED || status == NLOPT_STOPVAL_REACHED) {
    result.summary.termination = Termination::kConverged;
  } else if (status == NLOPT_MAXEVAL_REACHED || status == NLOPT_MAXTIME_REACHED) {
    result.summary.termination = Termination::kNoConvergence;
  } else {
    result.summary.termination = Termination::kFailed;
  }
  // Costs only where finite: a non-finite objective is never written.
  if (callback.first_value && std::isfinite(*callback.first_value)) result.summary.initial_cost = callback.first_value;
  if (std::isfinite(value) && value < std::numeric_limits<double>::max()) result.summary.final_cost = value;
  return result;
}

}  // namespace valvemap

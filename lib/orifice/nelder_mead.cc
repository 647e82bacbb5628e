#include "orifice/nelder_mead.h"

#include <nlopt.h>

#include <cmath>
#include <limits>

#include "base/error.h"

namespace valvemap {
namespace {

struct Callback {
  const std::function<double(const std::vector<double>&)>* objective;
  std::vector<double> point;
};

double Evaluate(unsigned n, const double* x, double* gradient, void* data) {
  VALVEMAP_CHECK(gradient == nullptr);  // derivative-free algorithm
  auto* callback = static_cast<Callback*>(data);
  callback->point.assign(x, x + n);
  const double value = (*callback->objective)(callback->point);
  return std::isfinite(value) ? value : std::numeric_limits<double>::max();
}

}  // namespace

NelderMeadResult MinimizeNelderMead(const std::function<double(const std::vector<double>&)>& objective,
                                    std::vector<double> start, const NelderMeadOptions& options) {
  const unsigned n = static_cast<unsigned>(start.size());
  VALVEMAP_CHECK(options.initial_step.size() == n);
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, n);
  Callback callback{&objective, {}};
  nlopt_set_min_objective(opt, Evaluate, &callback);
  if (!options.lower.empty()) nlopt_set_lower_bounds(opt, options.lower.data());
  if (!options.upper.empty()) nlopt_set_upper_bounds(opt, options.upper.data());
  nlopt_set_initial_step(opt, options.initial_step.data());
  nlopt_set_xtol_abs1(opt, options.xtol_abs);
  nlopt_set_ftol_rel(opt, options.ftol_rel);
  nlopt_set_maxeval(opt, options.max_evaluations);
  NelderMeadResult result;
  const nlopt_result status = nlopt_optimize(opt, start.data(), &result.value);
  result.evaluations = nlopt_get_numevals(opt);
  nlopt_destroy(opt);
  result.x = std::move(start);
  result.termination = nlopt_result_to_string(status);
  result.converged = status == NLOPT_XTOL_REACHED || status == NLOPT_FTOL_REACHED ||
                     status == NLOPT_STOPVAL_REACHED;
  return result;
}

}  // namespace valvemap

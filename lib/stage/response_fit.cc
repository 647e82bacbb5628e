#include "stage/response_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "base/error.h"
#include "stage/lti_simulation.h"

namespace valvemap {
namespace {

std::vector<double> Clamped(std::span<const double> values, const std::vector<FitParameter>& parameters) {
  std::vector<double> clamped(values.begin(), values.end());
  for (std::size_t i = 0; i < clamped.size(); ++i) {
    clamped[i] = std::clamp(clamped[i], parameters[i].lower, parameters[i].upper);
  }
  return clamped;
}

// Residuals y_sim - y of one record as a function of the parameters it depends on.
class RecordResidual {
 public:
  RecordResidual(const ResponseRecord& record, std::size_t run, std::vector<int> indices,
                 const std::vector<FitParameter>& parameters, const ResponseModel& model,
                 const std::vector<double>& full)
      : record_(record), run_(run), indices_(std::move(indices)), parameters_(parameters),
        model_(model), full_(full) {}

  bool operator()(double const* const* blocks, double* residuals) const {
    std::vector<double> values = full_;
    for (std::size_t i = 0; i < indices_.size(); ++i) values[static_cast<std::size_t>(indices_[i])] = blocks[i][0];
    const std::vector<double> simulated = SimulateRecord(record_, model_(Clamped(values, parameters_), run_));
    for (std::size_t k = 0; k < simulated.size(); ++k) {
      residuals[k] = simulated[k] - record_.y[k];
      if (!std::isfinite(residuals[k])) return false;
    }
    return true;
  }

 private:
  const ResponseRecord& record_;
  std::size_t run_;
  std::vector<int> indices_;
  const std::vector<FitParameter>& parameters_;
  const ResponseModel& model_;
  const std::vector<double>& full_;  // the solver's values of every parameter (fixed ones too)
};

std::vector<int> IndicesFor(const ResponseFitOptions& options, std::size_t run, std::size_t count) {
  if (!options.run_parameters.empty() && !options.run_parameters[run].empty()) return options.run_parameters[run];
  std::vector<int> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = static_cast<int>(i);
  return all;
}

double SumOfSquares(const std::vector<ResponseRecord>& records, const std::vector<FitParameter>& parameters,
                    const ResponseModel& model, std::span<const double> values) {
  double sum = 0.0;
  for (std::size_t run = 0; run < records.size(); ++run) {
    const std::vector<double> simulated = SimulateRecord(records[run], model(Clamped(values, parameters), run));
    for (std::size_t k = 0; k < simulated.size(); ++k) {
      const double e = simulated[k] - records[run].y[k];
      sum += e * e;
    }
  }
  return std::isfinite(sum) ? sum : std::numeric_limits<double>::max();
}

// Bounded Nelder-Mead (NLopt) over the free parameters from their initial values.
void InitialiseGlobally(const std::vector<ResponseRecord>& records, const std::vector<FitParameter>& parameters,
                        const ResponseModel& model, int evaluations, std::vector<double>& values) {
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!parameters[i].fixed) free.push_back(i);
  }
  if (free.empty()) return;
  nlopt::opt optimiser(nlopt::LN_NELDERMEAD, static_cast<unsigned>(free.size()));
  std::vector<double> lower, upper, step, x;
  for (std::size_t i : free) {
    lower.push_back(parameters[i].lower);
    upper.push_back(parameters[i].upper);
    x.push_back(values[i]);
    step.push_back(values[i] != 0.0 ? 0.3 * std::abs(values[i]) : 0.1 * records.front().ts_s * 10.0);
  }
  optimiser.set_lower_bounds(lower);
  optimiser.set_upper_bounds(upper);
  optimiser.set_initial_step(step);
  optimiser.set_maxeval(evaluations);
  optimiser.set_xtol_rel(1e-6);
  struct Context {
    const std::vector<ResponseRecord>* records;
    const std::vector<FitParameter>* parameters;
    const ResponseModel* model;
    const std::vector<std::size_t>* free;
    std::vector<double> values;
  } context{&records, &parameters, &model, &free, values};
  optimiser.set_min_objective(
      [](const std::vector<double>& z, std::vector<double>&, void* data) {
        auto* c = static_cast<Context*>(data);
        for (std::size_t j = 0; j < c->free->size(); ++j) c->values[(*c->free)[j]] = z[j];
        return SumOfSquares(*c->records, *c->parameters, *c->model, c->values);
      },
      &context);
  double best = 0.0;
  try {
    optimiser.optimize(x, best);
  } catch (const std::exception&) {
    // NLopt throws on roundoff-limited stops; x then holds the best point found, which is all
    // an initialisation needs.
  }
  for (std::size_t j = 0; j < free.size(); ++j) values[free[j]] = x[j];
}

}  // namespace

Expected<void> ResponseFitOptions::Validate(std::size_t parameters, std::size_t records) const {
  if (!run_parameters.empty() && run_parameters.size() != records) return UsageError("run_parameters must list every record");
  for (const auto& indices : run_parameters) {
    for (int index : indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= parameters) return UsageError("run_parameters index out of range");
    }
  }
  if (max_iterations < 1) return UsageError("max_iterations must be positive");
  return {};
}

std::vector<double> SimulateRecord(const ResponseRecord& record, const LtiResponse& response) {
  std::vector<double> y =
      SimulateResponse(response.g, record.u, record.ts_s, std::max(response.delay_s, 0.0), record.rest_input);
  for (double& value : y) value += response.offset;
  return y;
}

ResponseFit FitResponse(const std::vector<ResponseRecord>& records, const std::vector<FitParameter>& parameters,
                        const ResponseModel& model, const ResponseFitOptions& options) {
  VALVEMAP_CHECK(!records.empty() && !parameters.empty());
  VALVEMAP_CHECK(options.Validate(parameters.size(), records.size()).has_value());
  for (const ResponseRecord& record : records) {
    VALVEMAP_CHECK(record.u.size() == record.y.size() && record.u.size() >= 2 && record.ts_s > 0.0);
  }
  std::vector<double> values;
  for (const FitParameter& p : parameters) {
    VALVEMAP_CHECK(p.initial >= p.lower && p.initial <= p.upper);
    values.push_back(p.initial);
  }
  if (options.global_initialisation) {
    InitialiseGlobally(records, parameters, model, options.initialisation_evaluations, values);
  }

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    problem.AddParameterBlock(&values[i], 1);
    if (std::isfinite(parameters[i].lower)) problem.SetParameterLowerBound(&values[i], 0, parameters[i].lower);
    if (std::isfinite(parameters[i].upper)) problem.SetParameterUpperBound(&values[i], 0, parameters[i].upper);
  }
  for (std::size_t run = 0; run < records.size(); ++run) {
    std::vector<int> indices = IndicesFor(options, run, parameters.size());
    std::vector<double*> blocks;
    for (int index : indices) blocks.push_back(&values[static_cast<std::size_t>(index)]);
    auto* cost = new ceres::DynamicNumericDiffCostFunction<RecordResidual, ceres::CENTRAL>(
        new RecordResidual(records[run], run, indices, parameters, model, values));
    for (std::size_t i = 0; i < indices.size(); ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(static_cast<int>(records[run].y.size()));
    problem.AddResidualBlock(cost, nullptr, blocks);
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].fixed) problem.SetParameterBlockConstant(&values[i]);
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = 1e-12;
  solver_options.parameter_tolerance = 1e-10;
  solver_options.num_threads = 1;  // deterministic
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  ResponseFit fit;
  fit.parameters = Clamped(values, parameters);
  fit.converged = summary.IsSolutionUsable() && summary.termination_type == ceres::CONVERGENCE;
  fit.report = summary.BriefReport();

  std::vector<double> all_measured, all_simulated;
  std::size_t total = 0;
  for (std::size_t run = 0; run < records.size(); ++run) {
    fit.simulated.push_back(SimulateRecord(records[run], model(fit.parameters, run)));
    fit.per_run.push_back(EvaluateFit(records[run].y, fit.simulated.back()));
    all_measured.insert(all_measured.end(), records[run].y.begin(), records[run].y.end());
    all_simulated.insert(all_simulated.end(), fit.simulated.back().begin(), fit.simulated.back().end());
    total += records[run].y.size();
  }
  fit.overall = EvaluateFit(all_measured, all_simulated);

  std::vector<const double*> free_blocks;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!parameters[i].fixed) free_blocks.push_back(&values[i]);
  }
  if (free_blocks.empty()) {
    fit.standard_errors = std::vector<double>(parameters.size(), 0.0);
    return fit;
  }
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.null_space_rank = -1;
  covariance_options.min_reciprocal_condition_number = 1e-14;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  if (!covariance.Compute(free_blocks, &problem)) return fit;
  std::vector<double> matrix(free_blocks.size() * free_blocks.size());
  if (!covariance.GetCovarianceMatrix(free_blocks, matrix.data())) return fit;
  const double dof = static_cast<double>(total) - static_cast<double>(free_blocks.size());
  const double variance = dof > 0.0 ? 2.0 * summary.final_cost / dof : 0.0;
  std::vector<double> errors(parameters.size(), 0.0);
  std::size_t j = 0;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].fixed) continue;
    const double v = matrix[j * free_blocks.size() + j] * variance;
    if (!(v >= 0.0) || !std::isfinite(v)) return fit;
    errors[i] = std::sqrt(v);
    ++j;
  }
  fit.standard_errors = errors;
  return fit;
}

}  // namespace valvemap

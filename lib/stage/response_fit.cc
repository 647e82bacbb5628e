#include "stage/response_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "base/error.h"
#include "signal/ceres_summary.h"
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

// The record's response, from rest or from its estimated initial state.
std::vector<double> Simulated(const ResponseRecord& record, const LtiResponse& response, bool initial_state) {
  std::vector<double> simulated = SimulateRecord(record, response);
  if (initial_state) FitInitialState(record, response, false, simulated);
  return simulated;
}

// Simulated minus measured into `residuals` (record.y.size() values): every solver evaluation
// simulates the whole record, so the response from rest is written in place, not allocated.
// False when a residual is not finite.
bool SimulatedResiduals(const ResponseRecord& record, const LtiResponse& response, bool initial_state,
                        std::span<double> residuals) {
  if (initial_state) {
    const std::vector<double> simulated = Simulated(record, response, true);
    std::copy(simulated.begin(), simulated.end(), residuals.begin());
  } else {
    SimulateResponse(DiscretiseZoh(response.g, record.ts_s, std::max(response.delay_s, 0.0)), record.u, residuals,
                     record.rest_input);
    for (double& value : residuals) value += response.offset;  // as SimulateRecord
  }
  bool finite = true;
  for (std::size_t k = 0; k < residuals.size(); ++k) {
    residuals[k] -= record.y[k];
    finite = finite && std::isfinite(residuals[k]);
  }
  return finite;
}

// Residuals y_sim - y of one record as a function of the parameters it depends on.
class RecordResidual {
 public:
  RecordResidual(const ResponseRecord& record, std::size_t run, std::vector<int> indices,
                 const std::vector<FitParameter>& parameters, const ResponseModel& model,
                 const std::vector<double>& full, bool initial_state)
      : record_(record),
        run_(run),
        indices_(std::move(indices)),
        parameters_(parameters),
        model_(model),
        full_(full),
        initial_state_(initial_state) {}

  bool operator()(double const* const* blocks, double* residuals) const {
    std::vector<double> values = full_;
    for (std::size_t i = 0; i < indices_.size(); ++i) values[static_cast<std::size_t>(indices_[i])] = blocks[i][0];
    return SimulatedResiduals(record_, model_(Clamped(values, parameters_), run_), initial_state_,
                              {residuals, record_.y.size()});
  }

 private:
  const ResponseRecord& record_;
  std::size_t run_;
  std::vector<int> indices_;
  const std::vector<FitParameter>& parameters_;
  const ResponseModel& model_;
  const std::vector<double>& full_;  // the solver's values of every parameter (fixed ones too)
  bool initial_state_;
};

std::vector<int> IndicesFor(const ResponseFitOptions& options, std::size_t run, std::size_t count) {
  if (!options.run_parameters.empty() && !options.run_parameters[run].empty()) return options.run_parameters[run];
  std::vector<int> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = static_cast<int>(i);
  return all;
}

// `scratch` holds the residuals of the longest record (reused across evaluations).
double SumOfSquares(const std::vector<ResponseRecord>& records, const std::vector<FitParameter>& parameters,
                    const ResponseModel& model, std::span<const double> values, bool initial_state,
                    std::vector<double>& scratch) {
  double sum = 0.0;
  for (std::size_t run = 0; run < records.size(); ++run) {
    scratch.resize(std::max(scratch.size(), records[run].y.size()));
    const std::span<double> residuals(scratch.data(), records[run].y.size());
    SimulatedResiduals(records[run], model(Clamped(values, parameters), run), initial_state, residuals);
    for (double e : residuals) sum += e * e;
  }
  return std::isfinite(sum) ? sum : std::numeric_limits<double>::max();
}

// Bounded Nelder-Mead (NLopt) over the free parameters from their initial values.
void InitialiseGlobally(const std::vector<ResponseRecord>& records, const std::vector<FitParameter>& parameters,
                        const ResponseModel& model, int evaluations, bool initial_state, std::vector<double>& values) {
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
    bool initial_state;
    std::vector<double> scratch;
  } context{&records, &parameters, &model, &free, values, initial_state, {}};
  optimiser.set_min_objective(
      [](const std::vector<double>& z, std::vector<double>&, void* data) {
        auto* c = static_cast<Context*>(data);
        for (std::size_t j = 0; j < c->free->size(); ++j) c->values[(*c->free)[j]] = z[j];
        return SumOfSquares(*c->records, *c->parameters, *c->model, c->values, c->initial_state, c->scratch);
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
  if (!run_parameters.empty() && run_parameters.size() != records)
    return UsageError("run_parameters must list every record");
  for (const auto& indices : run_parameters) {
    for (int index : indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= parameters)
        return UsageError("run_parameters index out of range");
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

double FitInitialState(const ResponseRecord& record, const LtiResponse& response, bool constant,
                       std::vector<double>& simulated) {
  const DiscreteSystem system = DiscretiseZoh(response.g, record.ts_s, std::max(response.delay_s, 0.0));
  const auto n = static_cast<Eigen::Index>(record.y.size()), states = system.phi.rows();
  Eigen::MatrixXd design(n, states + (constant ? 1 : 0));
  Eigen::RowVectorXd free = system.c;
  for (Eigen::Index k = 0; k < n; ++k) {
    design.row(k).head(states) = free;
    if (constant) design(k, states) = 1.0;
    free = free * system.phi;
  }
  Eigen::VectorXd residual(n);
  for (Eigen::Index k = 0; k < n; ++k)
    residual(k) = record.y[static_cast<std::size_t>(k)] - simulated[static_cast<std::size_t>(k)];
  const Eigen::VectorXd coefficients = design.colPivHouseholderQr().solve(residual);
  const Eigen::VectorXd correction = design * coefficients;
  for (Eigen::Index k = 0; k < n; ++k) simulated[static_cast<std::size_t>(k)] += correction(k);
  return constant ? coefficients(states) : 0.0;
}

std::vector<double> SimulatedHalfWidth95(const std::function<std::vector<double>(std::span<const double>)>& simulate,
                                         std::span<const double> parameters, const ParameterCovariance& uncertainty) {
  std::vector<double> half_width = PropagatedStandardErrors(simulate, parameters, uncertainty);
  const double t975 = StudentT975(uncertainty.dof);
  for (double& value : half_width) value *= t975;
  return half_width;
}

Expected<ResponseFit> FitResponse(const std::vector<ResponseRecord>& records,
                                  const std::vector<FitParameter>& parameters, const ResponseModel& model,
                                  const ResponseFitOptions& options) {
  VALVEMAP_CHECK(!records.empty() && !parameters.empty());
  if (Expected<void> valid = options.Validate(parameters.size(), records.size()); !valid) {
    return std::unexpected(valid.error());
  }
  for (const ResponseRecord& record : records) {
    VALVEMAP_CHECK(record.u.size() == record.y.size() && record.u.size() >= 2 && record.ts_s > 0.0);
  }
  std::vector<double> values;
  for (const FitParameter& p : parameters) {
    VALVEMAP_CHECK(p.initial >= p.lower && p.initial <= p.upper);
    values.push_back(p.initial);
  }
  if (options.global_initialisation) {
    InitialiseGlobally(records, parameters, model, options.initialisation_evaluations, options.initial_state, values);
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
        new RecordResidual(records[run], run, indices, parameters, model, values, options.initial_state));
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
  // Ceres' gradient test is absolute (cost units per parameter unit): on a spool position in
  // metres (cost ~1e-9 m^2) against a damping of ~1e4 N s/m it holds at the start and the
  // solve stops there. The relative function and parameter tests alone end the solve.
  solver_options.gradient_tolerance = 0.0;
  solver_options.num_threads = 1;  // deterministic
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);

  ResponseFit fit;
  fit.parameters = Clamped(values, parameters);
  fit.summary = SummaryFromCeres(summary);
  fit.solver_report = summary.BriefReport();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const FitParameter& p = parameters[i];
    // Ceres projects onto an active bound exactly; the margin covers NLopt's stops beside it.
    const double margin = 1e-9 * std::max({std::abs(p.scale), std::abs(p.initial), std::abs(fit.parameters[i])});
    fit.on_bound.push_back(!p.fixed &&
                           (fit.parameters[i] - p.lower <= margin || p.upper - fit.parameters[i] <= margin));
  }

  std::vector<double> all_measured, all_simulated;
  std::size_t total = 0;
  for (std::size_t run = 0; run < records.size(); ++run) {
    fit.simulated.push_back(Simulated(records[run], model(fit.parameters, run), options.initial_state));
    fit.per_run.push_back(EvaluateFit(records[run].y, fit.simulated.back()));
    all_measured.insert(all_measured.end(), records[run].y.begin(), records[run].y.end());
    all_simulated.insert(all_simulated.end(), fit.simulated.back().begin(), fit.simulated.back().end());
    total += records[run].y.size();
  }
  fit.overall = EvaluateFit(all_measured, all_simulated);

  // Identifiability and covariance from the Jacobian at the optimum, scaled by the parameters'
  // magnitudes (the shared route of signal/identifiability.h and signal/parameter_covariance.h).
  std::vector<double*> free_blocks;
  std::vector<std::size_t> free_index;
  std::vector<std::string> free_names;
  std::vector<double> scales;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    // A parameter the solve left on its bound is held there (an active constraint): the data
    // say only that its best value lies beyond the bound, so it is neither in the covariance
    // nor in the identifiability check of the others.
    if (parameters[i].fixed || fit.on_bound[i]) continue;
    free_blocks.push_back(&values[i]);
    free_index.push_back(i);
    free_names.push_back(parameters[i].name);
    const double scale = parameters[i].scale > 0.0 ? parameters[i].scale : std::abs(parameters[i].initial);
    scales.push_back(scale > 0.0 ? scale : 1.0);
  }
  if (free_blocks.empty()) {
    fit.identifiability.identifiable = true;
    fit.standard_errors = std::vector<double>(parameters.size(), 0.0);
    return fit;
  }
  ceres::Problem::EvaluateOptions evaluate_options;
  evaluate_options.parameter_blocks = free_blocks;
  evaluate_options.num_threads = 1;
  double cost = 0.0;
  ceres::CRSMatrix jacobian;
  if (!problem.Evaluate(evaluate_options, &cost, nullptr, nullptr, &jacobian)) return fit;
  const auto p = static_cast<Eigen::Index>(free_blocks.size());
  // Row `row` of the Jacobian (unit of y per parameter unit), dense.
  const auto jacobian_row = [&jacobian, p](int row) {
    Eigen::VectorXd j_row = Eigen::VectorXd::Zero(p);
    for (int k = jacobian.rows[static_cast<std::size_t>(row)]; k < jacobian.rows[static_cast<std::size_t>(row) + 1];
         ++k) {
      j_row[jacobian.cols[static_cast<std::size_t>(k)]] = jacobian.values[static_cast<std::size_t>(k)];
    }
    return j_row;
  };
  const Eigen::VectorXd scale_vector = Eigen::Map<const Eigen::VectorXd>(scales.data(), p);
  Eigen::MatrixXd scaled_jtj = Eigen::MatrixXd::Zero(p, p);
  for (int row = 0; row < jacobian.num_rows; ++row) {
    scaled_jtj.selfadjointView<Eigen::Lower>().rankUpdate(jacobian_row(row).cwiseProduct(scale_vector));
  }
  scaled_jtj = scaled_jtj.selfadjointView<Eigen::Lower>();
  if (!scaled_jtj.allFinite()) return fit;
  fit.identifiability = CheckIdentifiability(scaled_jtj, free_names);
  if (!fit.identifiability.identifiable || total <= free_blocks.size()) return fit;

  std::vector<std::vector<double>> residuals;
  for (std::size_t run = 0; run < records.size(); ++run) {
    residuals.emplace_back(records[run].y.size());
    for (std::size_t k = 0; k < records[run].y.size(); ++k)
      residuals.back()[k] = fit.simulated[run][k] - records[run].y[k];
  }
  const std::vector<std::span<const double>> views(residuals.begin(), residuals.end());
  const ParameterCovariance free = CovarianceFromScaledJacobian(
      scaled_jtj, scales, 2.0 * cost, static_cast<double>(total), ResidualVarianceInflation(views));
  ParameterCovariance all = free;  // expanded to every parameter, fixed ones 0
  const auto n = static_cast<Eigen::Index>(parameters.size());
  all.covariance = Eigen::MatrixXd::Zero(n, n);
  all.standard_errors.assign(parameters.size(), 0.0);
  all.half_width_95.assign(parameters.size(), 0.0);
  for (std::size_t a = 0; a < free_index.size(); ++a) {
    all.standard_errors[free_index[a]] = free.standard_errors[a];
    all.half_width_95[free_index[a]] = free.half_width_95[a];
    for (std::size_t b = 0; b < free_index.size(); ++b) {
      all.covariance(static_cast<Eigen::Index>(free_index[a]), static_cast<Eigen::Index>(free_index[b])) =
          free.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
    }
  }
  // The band of y_sim: each residual row's unscaled Jacobian against the free covariance; the rows
  // follow the records in order (one residual block each).
  const double t975 = StudentT975(free.dof);
  int row = 0;
  for (const ResponseRecord& record : records) {
    std::vector<double>& band = fit.simulated_half_width_95.emplace_back(record.y.size(), 0.0);
    for (double& half_width : band) {
      const Eigen::VectorXd j_row = jacobian_row(row++);
      half_width = t975 * std::sqrt(std::max(0.0, j_row.dot(free.covariance * j_row)));
    }
  }
  fit.standard_errors = all.standard_errors;
  fit.uncertainty = std::move(all);
  return fit;
}

}  // namespace valvemap

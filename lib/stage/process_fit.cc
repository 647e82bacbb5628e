#include "stage/process_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "stage/lti_simulation.h"

namespace valvemap {
namespace {

bool IsFlat(const std::vector<double>& values) {
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  return !(*high - *low > 1e-12 * std::max(1.0, std::abs(*high)));
}

struct FirstOrderStart {
  double gain = 0.0;
  double tau_s = 0.0;
  double delay_s = 0.0;
  double offset = 0.0;
};

// Best first-order-plus-dead-time start on a log grid of time constants and a grid of delays.
FirstOrderStart GridStart(const ResponseRecord& record, bool offset) {
  const double duration = record.ts_s * static_cast<double>(record.u.size());
  const int taus = 24;
  const int delays = 11;
  const double tau_low = record.ts_s / 2.0, tau_high = duration / 2.0;
  const double delay_high = std::min(duration / 10.0, 20.0 * record.ts_s);
  FirstOrderStart best;
  double best_cost = std::numeric_limits<double>::infinity();
  const auto n = static_cast<Eigen::Index>(record.y.size());
  const Eigen::Map<const Eigen::VectorXd> y(record.y.data(), n);
  for (int i = 0; i < taus; ++i) {
    const double tau = tau_low * std::pow(tau_high / tau_low, i / (taus - 1.0));
    for (int j = 0; j < delays; ++j) {
      const double delay = delay_high * j / (delays - 1.0);
      const std::vector<double> r = SimulateResponse({{1.0}, {tau, 1.0}}, record.u, record.ts_s, delay);
      Eigen::MatrixXd design(n, offset ? 2 : 1);
      design.col(0) = Eigen::Map<const Eigen::VectorXd>(r.data(), n);
      if (offset) design.col(1).setOnes();
      const Eigen::VectorXd coefficients = design.colPivHouseholderQr().solve(y);
      const double cost = (design * coefficients - y).squaredNorm();
      if (cost < best_cost) {
        best_cost = cost;
        best = {coefficients(0), tau, delay, offset ? coefficients(1) : 0.0};
      }
    }
  }
  return best;
}

}  // namespace

Expected<ProcessFit> FitProcessModel(const ResponseRecord& record, const ProcessModelSpec& spec,
                                     const ProcessFitOptions& options) {
  if (record.u.size() < 10) {
    return BadInput(record.name + ": record too short for a process model fit (" +
                    std::to_string(record.u.size()) + " samples, need at least 10)");
  }
  if (IsFlat(record.u)) return BadInput(record.name + ": the input is flat (no excitation), nothing to identify");
  if (IsFlat(record.y)) return BadInput(record.name + ": the output is flat (no response to the input)");

  const FirstOrderStart start = GridStart(record, options.offset);
  const double duration = record.ts_s * static_cast<double>(record.u.size());
  const double t_low = record.ts_s / 100.0, t_high = 100.0 * duration;
  const double inf = std::numeric_limits<double>::infinity();
  const auto time_constant = [&](double value) { return FitParameter{"", std::clamp(value, t_low, t_high), t_low, t_high}; };
  // Named below from spec.ParameterNames(), the one list of names.
  std::vector<FitParameter> parameters{{"", start.gain, -inf, inf}};
  if (spec.underdamped) {
    parameters.push_back(time_constant(start.tau_s / 2.0));
    parameters.push_back({"", 0.7, 0.0, 1.0});
    if (spec.poles == 3) parameters.push_back(time_constant(start.tau_s / 4.0));
  } else {
    // Split the first-order time constant so the sum (the mean residence time) is kept.
    const double shares[3][3] = {{1.0, 0, 0}, {0.7, 0.3, 0}, {0.6, 0.3, 0.1}};
    for (int i = 0; i < spec.poles; ++i) parameters.push_back(time_constant(start.tau_s * shares[spec.poles - 1][i]));
  }
  if (spec.zero) parameters.push_back({"", 0.0, -t_high, t_high});
  if (spec.delay) parameters.push_back({"", start.delay_s, 0.0, duration / 2.0});
  parameters.push_back({"", start.offset, -inf, inf, !options.offset});
  const std::vector<std::string> names = spec.ParameterNames();
  VALVEMAP_CHECK(names.size() == parameters.size());
  for (std::size_t i = 0; i < names.size(); ++i) parameters[i].name = names[i];

  const ResponseModel model = [&spec](std::span<const double> p, std::size_t) { return ProcessResponse(spec, p); };
  ResponseFitOptions fit_options;
  fit_options.max_iterations = options.max_iterations;
  fit_options.global_initialisation = true;
  ProcessFit result;
  result.fit = FitResponse({record}, parameters, model, fit_options);
  result.model = {spec, result.fit.parameters};
  return result;
}

}  // namespace valvemap

#include "stage/process_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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
  std::vector<double> offsets;  // per record
  double cost = 0.0;            // sum of squared errors, unit of y squared
};

// Best first-order-plus-dead-time start on a log grid of time constants and a grid of delays,
// over every record at once: one gain, an offset per record (linear least squares).
FirstOrderStart GridStart(const std::vector<ResponseRecord>& records, bool offset) {
  const ResponseRecord& first = records.front();
  const double duration = first.ts_s * static_cast<double>(first.u.size());
  const int taus = 24;
  const int delays = 11;
  const double tau_low = first.ts_s / 2.0, tau_high = duration / 2.0;
  const double delay_high = std::min(duration / 10.0, 20.0 * first.ts_s);
  Eigen::Index n = 0;
  for (const ResponseRecord& record : records) n += static_cast<Eigen::Index>(record.y.size());
  const auto offsets = static_cast<Eigen::Index>(offset ? records.size() : 0);
  Eigen::VectorXd y(n);
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(n, 1 + offsets);
  for (Eigen::Index row = 0, run = 0; run < static_cast<Eigen::Index>(records.size()); ++run) {
    for (double value : records[static_cast<std::size_t>(run)].y) {
      y(row) = value;
      if (offset) design(row, 1 + run) = 1.0;
      ++row;
    }
  }
  FirstOrderStart best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < taus; ++i) {
    const double tau = tau_low * std::pow(tau_high / tau_low, i / (taus - 1.0));
    for (int j = 0; j < delays; ++j) {
      const double delay = delay_high * j / (delays - 1.0);
      Eigen::Index row = 0;
      for (const ResponseRecord& record : records) {
        for (double value : SimulateResponse({{1.0}, {tau, 1.0}}, record.u, record.ts_s, delay)) design(row++, 0) = value;
      }
      const Eigen::VectorXd coefficients = design.colPivHouseholderQr().solve(y);
      const double cost = (design * coefficients - y).squaredNorm();
      if (cost < best.cost) {
        best = {coefficients(0), tau, delay, std::vector<double>(records.size(), 0.0), cost};
        for (Eigen::Index r = 0; r < offsets; ++r) best.offsets[static_cast<std::size_t>(r)] = coefficients(1 + r);
      }
    }
  }
  return best;
}

}  // namespace

std::string OffsetName(std::size_t run) { return run == 0 ? "offset" : "offset_" + std::to_string(run + 1); }

Expected<ProcessFit> FitProcessModel(const std::vector<ResponseRecord>& records, const ProcessModelSpec& spec,
                                     const ProcessFitOptions& options) {
  VALVEMAP_CHECK(!records.empty());
  double ts_low = std::numeric_limits<double>::infinity(), longest = 0.0, shortest = ts_low;
  for (const ResponseRecord& record : records) {
    if (record.u.size() < 10) {
      return BadInput(record.name + ": record too short for a process model fit (" +
                      std::to_string(record.u.size()) + " samples, need at least 10)");
    }
    if (IsFlat(record.u)) return BadInput(record.name + ": the input is flat (no excitation), nothing to identify");
    if (IsFlat(record.y)) return BadInput(record.name + ": the output is flat (no response to the input)");
    const double duration = record.ts_s * static_cast<double>(record.u.size());
    ts_low = std::min(ts_low, record.ts_s);
    longest = std::max(longest, duration);
    shortest = std::min(shortest, duration);
  }

  const FirstOrderStart start = GridStart(records, options.offset);
  const double t_low = ts_low / 100.0, t_high = 100.0 * longest;
  const double inf = std::numeric_limits<double>::infinity();
  const auto time_constant = [&](double value) { return FitParameter{"", std::clamp(value, t_low, t_high), t_low, t_high}; };
  const std::vector<std::string> names = spec.ParameterNames();
  const std::size_t dynamics = names.size() - 1;
  // Record `run` sees the shared dynamics and its own offset, in ParameterNames() order.
  const ResponseModel model = [&spec, dynamics](std::span<const double> p, std::size_t run) {
    std::vector<double> own(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(dynamics));
    own.push_back(p[dynamics + run]);
    return ProcessResponse(spec, own);
  };
  ResponseFitOptions fit_options;
  fit_options.max_iterations = options.max_iterations;
  fit_options.global_initialisation = true;
  fit_options.initial_state = options.initial_state;
  for (std::size_t run = 0; run < records.size(); ++run) {
    std::vector<int> indices(dynamics);
    std::iota(indices.begin(), indices.end(), 0);
    indices.push_back(static_cast<int>(dynamics + run));
    fit_options.run_parameters.push_back(std::move(indices));
  }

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
  if (spec.delay) parameters.push_back({"", std::min(start.delay_s, shortest / 2.0), 0.0, shortest / 2.0});
  VALVEMAP_CHECK(parameters.size() == dynamics);
  for (std::size_t i = 0; i < dynamics; ++i) parameters[i].name = names[i];
  for (std::size_t run = 0; run < records.size(); ++run) {
    parameters.push_back({OffsetName(run), start.offsets[run], -inf, inf, !options.offset});
  }
  ProcessFit result;
  result.fit = FitResponse(records, parameters, model, fit_options);
  result.offsets.assign(result.fit.parameters.begin() + static_cast<std::ptrdiff_t>(dynamics), result.fit.parameters.end());
  result.model = {spec, {result.fit.parameters.begin(), result.fit.parameters.begin() + static_cast<std::ptrdiff_t>(dynamics + 1)}};
  return result;
}

}  // namespace valvemap

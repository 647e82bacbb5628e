#include "stage/process_fit.h"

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
// over every record at once: one gain, an offset per record (linear least squares). For a grid
// point with unit-gain response s, that least-squares problem has a closed form: the gain is
// sum (s - s_r)(y - y_r) / sum (s - s_r)^2 over all samples, s_r and y_r the means of record r,
// its offset y_r - gain s_r, and the cost sum (y - y_r)^2 - gain sum (s - s_r)(y - y_r)
// (without offsets the same with the means 0). Each response is simulated into one buffer.
FirstOrderStart GridStart(const std::vector<ResponseRecord>& records, bool offset) {
  const ResponseRecord& first = records.front();
  const double duration = first.ts_s * static_cast<double>(first.u.size());
  const int taus = 24;
  const int delays = 11;
  const double tau_low = first.ts_s / 2.0, tau_high = duration / 2.0;
  const double delay_high = std::min(duration / 10.0, 20.0 * first.ts_s);
  std::size_t longest = 0;
  std::vector<double> y_mean(records.size(), 0.0);
  double yy = 0.0;  // sum (y - y_r)^2 over every record
  for (std::size_t run = 0; run < records.size(); ++run) {
    const std::vector<double>& y = records[run].y;
    longest = std::max(longest, y.size());
    if (offset) y_mean[run] = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
    for (double value : y) yy += (value - y_mean[run]) * (value - y_mean[run]);
  }
  std::vector<double> response(longest);
  std::vector<double> s_mean(records.size(), 0.0);
  FirstOrderStart best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < taus; ++i) {
    const double tau = tau_low * std::pow(tau_high / tau_low, i / (taus - 1.0));
    for (int j = 0; j < delays; ++j) {
      const double delay = delay_high * j / (delays - 1.0);
      double ss = 0.0, sy = 0.0;
      for (std::size_t run = 0; run < records.size(); ++run) {
        const ResponseRecord& record = records[run];
        const std::span<double> s(response.data(), record.u.size());
        SimulateResponse(DiscretiseZoh({{1.0}, {tau, 1.0}}, record.ts_s, delay), record.u, s);
        if (offset) s_mean[run] = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
        for (std::size_t k = 0; k < s.size(); ++k) {
          const double centred = s[k] - s_mean[run];
          ss += centred * centred;
          sy += centred * (record.y[k] - y_mean[run]);
        }
      }
      const double gain = ss > 0.0 ? sy / ss : 0.0;
      const double cost = yy - gain * sy;
      if (cost < best.cost) {
        best = {gain, tau, delay, std::vector<double>(records.size(), 0.0), cost};
        for (std::size_t run = 0; run < records.size(); ++run) best.offsets[run] = y_mean[run] - gain * s_mean[run];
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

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

// The best of a grid of unit-gain candidate responses, over every record at once: one gain, an
// offset per record (linear least squares). For a candidate with unit-gain response s, that
// problem has a closed form: the gain is sum (s - s_r)(y - y_r) / sum (s - s_r)^2 over all
// samples, s_r and y_r the means of record r, its offset y_r - gain s_r, and the cost
// sum (y - y_r)^2 - gain sum (s - s_r)(y - y_r) (without offsets the same with the means 0).
// Each response is simulated into one buffer.
struct GridStart {
  std::size_t candidate = 0;  // index into the candidates
  double gain = 0.0;
  std::vector<double> offsets;  // per record
  double cost = 0.0;            // sum of squared errors, unit of y squared
};

struct GridCandidate {
  TransferFunction g;  // unit static gain
  double delay_s = 0.0;
};

GridStart BestCandidate(const std::vector<ResponseRecord>& records, bool offset,
                        const std::vector<GridCandidate>& candidates) {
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
  GridStart best;
  best.cost = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    double ss = 0.0, sy = 0.0;
    for (std::size_t run = 0; run < records.size(); ++run) {
      const ResponseRecord& record = records[run];
      const std::span<double> s(response.data(), record.u.size());
      SimulateResponse(DiscretiseZoh(candidates[i].g, record.ts_s, candidates[i].delay_s), record.u, s);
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
      best = {i, gain, std::vector<double>(records.size(), 0.0), cost};
      for (std::size_t run = 0; run < records.size(); ++run) best.offsets[run] = y_mean[run] - gain * s_mean[run];
    }
  }
  return best;
}

// A log grid of 24 values from `low` to `high`.
std::vector<double> LogGrid(double low, double high) {
  const int points = 24;
  std::vector<double> grid;
  for (int i = 0; i < points; ++i) grid.push_back(low * std::pow(high / low, i / (points - 1.0)));
  return grid;
}

// First-order-plus-dead-time candidates, 1 / (tau s + 1) e^{-Td s}: a log grid of time constants
// from half a sample to half the first record, delays from 0 to the lesser of a tenth of the record
// and 20 samples.
std::vector<GridCandidate> FirstOrderCandidates(const ResponseRecord& first) {
  const double duration = first.ts_s * static_cast<double>(first.u.size());
  const int delays = 11;
  const double delay_high = std::min(duration / 10.0, 20.0 * first.ts_s);
  std::vector<GridCandidate> candidates;
  for (double tau : LogGrid(first.ts_s / 2.0, duration / 2.0)) {
    for (int j = 0; j < delays; ++j) candidates.push_back({{{1.0}, {tau, 1.0}}, delay_high * j / (delays - 1.0)});
  }
  return candidates;
}

// Underdamped-pair candidates, 1 / (Tw^2 s^2 + 2 zeta Tw s + 1) e^{-Td s} at the first-order
// grid's delay: a lightly damped resonance has a basin narrow in zeta (the Linköping actuator
// settles at zeta ~ 0.04), which a first-order start mapped onto zeta = 0.7 misses, leaving the
// local search in a spurious minimum near the Nyquist frequency.
const double kZetaGrid[] = {0.02, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0};

std::vector<GridCandidate> UnderdampedCandidates(const ResponseRecord& first, double delay_s) {
  const double duration = first.ts_s * static_cast<double>(first.u.size());
  std::vector<GridCandidate> candidates;
  for (double tw : LogGrid(first.ts_s / 2.0, duration / 2.0)) {
    for (double zeta : kZetaGrid) candidates.push_back({{{1.0}, {tw * tw, 2.0 * zeta * tw, 1.0}}, delay_s});
  }
  return candidates;
}

}  // namespace

std::string OffsetName(std::size_t run) { return run == 0 ? "offset" : "offset_" + std::to_string(run + 1); }

Expected<void> ProcessFitOptions::Validate() const {
  if (max_iterations < 1) return UsageError("max_iterations must be positive");
  return {};
}

Expected<ProcessFit> FitProcessModel(const std::vector<ResponseRecord>& records, const ProcessModelSpec& spec,
                                     const ProcessFitOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(!records.empty());
  double ts_low = std::numeric_limits<double>::infinity(), longest = 0.0, shortest = ts_low;
  for (const ResponseRecord& record : records) {
    if (record.u.size() < 10) {
      return BadInput(record.name + ": record too short for a process model fit (" + std::to_string(record.u.size()) +
                      " samples, need at least 10)");
    }
    if (IsFlat(record.u)) return BadInput(record.name + ": the input is flat (no excitation), nothing to identify");
    if (IsFlat(record.y)) return BadInput(record.name + ": the output is flat (no response to the input)");
    const double duration = record.ts_s * static_cast<double>(record.u.size());
    ts_low = std::min(ts_low, record.ts_s);
    longest = std::max(longest, duration);
    shortest = std::min(shortest, duration);
  }

  const std::vector<GridCandidate> first_order = FirstOrderCandidates(records.front());
  GridStart start = BestCandidate(records, options.offset, first_order);
  const double tau_s = first_order[start.candidate].g.denominator[0];
  const double delay_s = first_order[start.candidate].delay_s;
  double tw_s = tau_s / 2.0, zeta = 0.7;
  if (spec.underdamped) {
    const std::vector<GridCandidate> pair = UnderdampedCandidates(records.front(), delay_s);
    start = BestCandidate(records, options.offset, pair);
    const std::vector<double>& d = pair[start.candidate].g.denominator;  // Tw^2, 2 zeta Tw, 1
    tw_s = std::sqrt(d[0]);
    zeta = d[1] / (2.0 * tw_s);
  }
  const double t_low = ts_low / 100.0, t_high = 100.0 * longest;
  const double inf = std::numeric_limits<double>::infinity();
  const auto time_constant = [&](double value) {
    return FitParameter{"", std::clamp(value, t_low, t_high), t_low, t_high};
  };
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
    parameters.push_back(time_constant(tw_s));
    parameters.push_back({"", zeta, 0.0, 1.0});
    if (spec.poles == 3) parameters.push_back(time_constant(tau_s / 4.0));
  } else {
    // Split the first-order time constant so the sum (the mean residence time) is kept.
    const double shares[3][3] = {{1.0, 0, 0}, {0.7, 0.3, 0}, {0.6, 0.3, 0.1}};
    for (int i = 0; i < spec.poles; ++i) parameters.push_back(time_constant(tau_s * shares[spec.poles - 1][i]));
  }
  if (spec.zero) parameters.push_back({"", 0.0, -t_high, t_high});
  if (spec.delay) parameters.push_back({"", std::min(delay_s, shortest / 2.0), 0.0, shortest / 2.0});
  VALVEMAP_CHECK(parameters.size() == dynamics);
  for (std::size_t i = 0; i < dynamics; ++i) parameters[i].name = names[i];
  for (std::size_t run = 0; run < records.size(); ++run) {
    parameters.push_back({OffsetName(run), start.offsets[run], -inf, inf, !options.offset});
  }
  ProcessFit result;
  Expected<ResponseFit> fitted = FitResponse(records, parameters, model, fit_options);
  if (!fitted) return std::unexpected(fitted.error());
  result.fit = std::move(*fitted);
  result.offsets.assign(result.fit.parameters.begin() + static_cast<std::ptrdiff_t>(dynamics),
                        result.fit.parameters.end());
  result.model = {
      spec, {result.fit.parameters.begin(), result.fit.parameters.begin() + static_cast<std::ptrdiff_t>(dynamics + 1)}};
  return result;
}

}  // namespace valvemap

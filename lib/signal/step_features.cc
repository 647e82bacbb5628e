#include "signal/step_features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

namespace valvemap {
namespace {

double Mean(std::span<const double> values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

}  // namespace

std::vector<InputPlateau> FindInputPlateaus(std::span<const double> u, double tolerance, std::size_t min_samples) {
  std::vector<InputPlateau> plateaus;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= u.size(); ++i) {
    if (i < u.size() && std::abs(u[i] - u[begin]) <= tolerance) continue;
    if (i - begin >= min_samples) plateaus.push_back({begin, i, Mean(u.subspan(begin, i - begin))});
    begin = i;
  }
  return plateaus;
}

Expected<void> StepFeatureOptions::Validate() const {
  if (!(settle_window_fraction > 0.0 && settle_window_fraction < 0.5)) {
    return UsageError("settle window fraction must be in (0, 0.5)");
  }
  if (!(settle_tolerance > 0.0)) return UsageError("settle tolerance must be positive");
  return {};
}

Expected<StepFeatures> ExtractStepFeatures(std::span<const double> u, std::span<const double> y, double ts_s,
                                           const std::string& source, const StepFeatureOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(u.size() == y.size() && ts_s > 0.0);
  if (u.size() < 10)
    return BadInput(source + ": record too short for a step response (" + std::to_string(u.size()) + " samples)");
  // The step: the split that best separates the input into two means (the single change-point
  // estimator, weight sqrt(i (n - i)) / n), robust to noise on a measured input, unlike the
  // largest sample-to-sample jump. Prefix sums keep it O(n).
  std::vector<double> prefix(u.size() + 1, 0.0);
  for (std::size_t i = 0; i < u.size(); ++i) prefix[i + 1] = prefix[i] + u[i];
  const double n = static_cast<double>(u.size());
  std::size_t step = 1;
  double best = -1.0;
  for (std::size_t i = 1; i < u.size(); ++i) {
    const double before = prefix[i] / static_cast<double>(i);
    const double after = (prefix[u.size()] - prefix[i]) / (n - static_cast<double>(i));
    const double score =
        std::abs(after - before) * std::sqrt(static_cast<double>(i) * (n - static_cast<double>(i))) / n;
    if (score > best) best = score, step = i;
  }
  const double jump = std::abs((prefix[u.size()] - prefix[step]) / (n - static_cast<double>(step)) -
                               prefix[step] / static_cast<double>(step));
  const double u_scale =
      std::max(std::abs(*std::max_element(u.begin(), u.end())), std::abs(*std::min_element(u.begin(), u.end())));
  if (!(jump > options.flat_tolerance * u_scale) || jump == 0.0)
    return BadInput(source + ": no step in the input (the command is flat)");

  const std::size_t window = std::max<std::size_t>(
      2, static_cast<std::size_t>(options.settle_window_fraction * static_cast<double>(u.size())));
  if (step + 2 * window > u.size()) {
    return BadInput(source + ": the step comes too late in the record to see the response");
  }
  StepFeatures features;
  features.step_index = step;
  features.step_time_s = static_cast<double>(step) * ts_s;
  features.initial_input = Mean(u.subspan(0, step));
  features.input_change = Mean(u.subspan(step, u.size() - step)) - features.initial_input;
  features.initial_output = Mean(y.subspan(0, step));
  features.final_output = Mean(y.subspan(y.size() - window, window));
  const double dy = features.final_output - features.initial_output;
  const double y_scale =
      std::max(std::abs(*std::max_element(y.begin(), y.end())), std::abs(*std::min_element(y.begin(), y.end())));
  // Spread of the samples about their own means: a change smaller than the noise is no response.
  double noise = 0.0;
  for (std::size_t i = y.size() - window; i < y.size(); ++i) noise += std::pow(y[i] - features.final_output, 2);
  noise = std::sqrt(noise / static_cast<double>(window));
  if (!(std::abs(dy) > std::max(options.flat_tolerance * y_scale, 1e-12)) || std::abs(dy) < 3.0 * noise) {
    return BadInput(source + ": the response is flat (no output change after the step)");
  }
  features.gain = dy / features.input_change;

  // First sample past 63.2 % of the change (1 - 1/e).
  const double level = features.initial_output + (1.0 - std::exp(-1.0)) * dy;
  std::size_t crossing = y.size();
  for (std::size_t i = step; i < y.size(); ++i) {
    if ((y[i] - level) * (dy > 0 ? 1.0 : -1.0) >= 0.0) {
      crossing = i;
      break;
    }
  }
  if (crossing >= y.size() - window) {
    return BadInput(source +
                    ": the response never reaches 63 % of its change: the record is shorter than the time constant");
  }
  features.t63_s = static_cast<double>(crossing - step) * ts_s;

  const std::size_t half = window / 2;
  const double early = Mean(y.subspan(y.size() - window, half));
  const double late = Mean(y.subspan(y.size() - half, half));
  features.drift_fraction = (late - early) / dy;
  // A drift within three standard errors of the two half-window means is noise, not motion.
  const double drift_noise = 3.0 * noise * std::sqrt(2.0 / static_cast<double>(half));
  if (std::abs(late - early) > std::max(options.settle_tolerance * std::abs(dy), drift_noise)) {
    // A first-order response cut off before one time constant reaches 63 % of its last value
    // after more than half of the record (0.51 of it when cut at one time constant).
    const double after_step_s = static_cast<double>(y.size() - step) * ts_s;
    if (features.t63_s > 0.5 * after_step_s) {
      char message[160];
      std::snprintf(message, sizeof message,
                    ": the response is still rising at the end: the record (%.3g s after the step) is shorter than the "
                    "time constant",
                    after_step_s);
      return BadInput(source + message);
    }
    char message[160];
    std::snprintf(message, sizeof message,
                  ": the response does not settle within the record (drift %.1f %% of the step over the last %.3g s)",
                  100.0 * std::abs(features.drift_fraction), static_cast<double>(window) * ts_s);
    return BadInput(source + message);
  }
  return features;
}

}  // namespace valvemap

#include "proof/step_metrics.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace valvemap::proof {
namespace {

// Time at which (y - initial) / change first reaches `level` after `begin`, linearly interpolated;
// negative when it never does.
double FirstCrossing(std::span<const double> t, std::span<const double> y, std::size_t begin, double initial,
                     double change, double level) {
  for (std::size_t k = begin; k < y.size(); ++k) {
    const double f = (y[k] - initial) / change;
    if (f < level) continue;
    if (k == begin) return t[k];
    const double f_previous = (y[k - 1] - initial) / change;
    return t[k - 1] + (t[k] - t[k - 1]) * (level - f_previous) / (f - f_previous);
  }
  return -1.0;
}

}  // namespace

StepMetrics MeasureStep(std::span<const double> t, std::span<const double> y, double step_time_s, double initial,
                        double step, double band, double final_fraction) {
  VALVEMAP_CHECK(t.size() == y.size() && y.size() >= 2 && step != 0.0);
  VALVEMAP_CHECK(final_fraction > 0.0 && final_fraction < 1.0);
  const std::size_t begin = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), step_time_s) - t.begin());
  VALVEMAP_CHECK(begin < y.size());
  const std::size_t tail =
      std::max<std::size_t>(1, static_cast<std::size_t>(final_fraction * static_cast<double>(y.size() - begin)));
  double sum = 0.0;
  for (std::size_t k = y.size() - tail; k < y.size(); ++k) sum += y[k];
  StepMetrics m;
  m.final_value = sum / static_cast<double>(tail);
  m.steady_state_error_pct = 100.0 * (initial + step - m.final_value) / step;
  const double change = m.final_value - initial;
  if (change == 0.0 || (change > 0.0) != (step > 0.0)) return m;  // did not move the right way
  const double t10 = FirstCrossing(t, y, begin, initial, change, 0.1);
  const double t90 = FirstCrossing(t, y, begin, initial, change, 0.9);
  m.rose = t10 >= 0.0 && t90 >= 0.0;
  if (m.rose) m.rise_time_s = t90 - t10;
  double peak = 0.0;
  std::size_t last_outside = begin;
  for (std::size_t k = begin; k < y.size(); ++k) {
    const double f = (y[k] - initial) / change;
    peak = std::max(peak, f);
    if (std::abs(f - 1.0) > band) last_outside = k;
  }
  m.overshoot_pct = 100.0 * std::max(0.0, peak - 1.0);
  m.settling_time_s = (last_outside + 1 < y.size() ? t[last_outside + 1] : t.back()) - step_time_s;
  return m;
}

std::optional<CommandStep> FindCommandStep(std::span<const double> t, std::span<const double> command) {
  VALVEMAP_CHECK(t.size() == command.size());
  for (std::size_t k = 1; k < command.size(); ++k) {
    if (command[k] != command[0]) return CommandStep{k, t[k], command[0], command[k] - command[0]};
  }
  return std::nullopt;
}

std::optional<StepMetrics> MeasureCommandedStep(std::span<const double> t, std::span<const double> command,
                                                std::span<const double> y) {
  const std::optional<CommandStep> step = FindCommandStep(t, command);
  if (!step) return std::nullopt;
  return MeasureStep(t, y, step->time_s, step->initial, step->step);
}

}  // namespace valvemap::proof

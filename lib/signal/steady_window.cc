#include "signal/steady_window.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace valvemap {
namespace {

// Running mean and sum of squared deviations (Welford), numerically stable for long windows.
struct RunningStats {
  std::size_t n = 0;
  double mean = 0.0;
  double m2 = 0.0;
  void Add(double v) {
    ++n;
    const double delta = v - mean;
    mean += delta / static_cast<double>(n);
    m2 += delta * (v - mean);
  }
  double spread() const { return n > 1 ? std::sqrt(m2 / static_cast<double>(n - 1)) : 0.0; }
};

}  // namespace

Expected<void> SteadyWindowOptions::Validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(x_tolerance_m)) return UsageError("steady window: x tolerance must be > 0 m");
  if (!positive(dp_tolerance_Pa)) return UsageError("steady window: dP tolerance must be > 0 Pa");
  if (!(std::isfinite(dp_tolerance_rel) && dp_tolerance_rel >= 0.0)) {
    return UsageError("steady window: relative dP tolerance must be >= 0");
  }
  if (!(std::isfinite(min_duration_s) && min_duration_s >= 0.0)) {
    return UsageError("steady window: minimum duration must be >= 0 s");
  }
  if (min_samples < 2) return UsageError("steady window: at least 2 samples per window");
  if (!(settle_fraction >= 0.0 && settle_fraction < 1.0)) {
    return UsageError("steady window: settle fraction must be in [0, 1)");
  }
  if (confirm_samples < 1) return UsageError("steady window: confirm samples must be >= 1");
  return {};
}

std::vector<SteadyWindow> FindSteadyWindows(std::span<const double> t_s, std::span<const double> x_m,
                                            std::span<const double> dp_Pa, std::span<const double> q_m3_per_s,
                                            const SteadyWindowOptions& options) {
  VALVEMAP_CHECK(x_m.size() == t_s.size() && dp_Pa.size() == t_s.size() && q_m3_per_s.size() == t_s.size());
  std::vector<SteadyWindow> windows;
  const std::size_t n = t_s.size();

  // Emits the window [begin, end) (segment bounds, spikes included) if long enough; the
  // statistics skip the settle part and the samples flagged out of tolerance.
  std::vector<char> outlier(n, 0);
  auto close = [&](std::size_t begin, std::size_t end) {
    if (end <= begin) return;
    const std::size_t settle = static_cast<std::size_t>(options.settle_fraction * static_cast<double>(end - begin));
    const std::size_t first = begin + settle;
    if (first >= end || t_s[end - 1] - t_s[first] < options.min_duration_s) return;
    RunningStats x, dp, q;
    for (std::size_t i = first; i < end; ++i) {
      if (outlier[i]) continue;
      x.Add(x_m[i]);
      dp.Add(dp_Pa[i]);
      q.Add(q_m3_per_s[i]);
    }
    if (x.n < options.min_samples) return;
    windows.push_back(
        {first, end, x.n, t_s[first], t_s[end - 1], x.mean, x.spread(), dp.mean, dp.spread(), q.mean, q.spread()});
  };

  std::size_t begin = 0;
  RunningStats x, dp;  // the current window's reference (in-tolerance samples only)
  std::size_t out_run = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool inside =
        x.n == 0 || (std::abs(x_m[i] - x.mean) <= options.x_tolerance_m &&
                     std::abs(dp_Pa[i] - dp.mean) <=
                         std::max(options.dp_tolerance_Pa, options.dp_tolerance_rel * std::abs(dp.mean)));
    if (inside) {
      out_run = 0;
      x.Add(x_m[i]);
      dp.Add(dp_Pa[i]);
      continue;
    }
    outlier[i] = 1;
    if (++out_run < options.confirm_samples) continue;
    // The condition changed: the window ends before the run of out-of-tolerance samples,
    // which start the next one.
    const std::size_t next = i + 1 - out_run;
    close(begin, next);
    begin = next;
    x = {};
    dp = {};
    out_run = 0;
    for (std::size_t k = next; k <= i; ++k) {
      outlier[k] = 0;
      x.Add(x_m[k]);
      dp.Add(dp_Pa[k]);
    }
  }
  close(begin, n);
  return windows;
}

std::vector<bool> HeldSpoolSamples(std::span<const double> t_s, std::span<const double> x_m,
                                   std::span<const double> dp_Pa, std::span<const double> q_m3_per_s,
                                   SteadyWindowOptions spool) {
  spool.dp_tolerance_Pa = 1e12;  // a pressure drop no recording exceeds [Pa]: any load
  spool.settle_fraction = 0.0;
  spool.min_duration_s = kHeldSpoolMinimum_s;
  spool.min_samples = kHeldSpoolMinimumSamples;
  std::vector<bool> held(x_m.size(), false);
  for (const SteadyWindow& window : FindSteadyWindows(t_s, x_m, dp_Pa, q_m3_per_s, spool)) {
    std::fill(held.begin() + static_cast<std::ptrdiff_t>(window.begin),
              held.begin() + static_cast<std::ptrdiff_t>(window.end), true);
  }
  return held;
}

}  // namespace valvemap

#include "proof/lffc_score.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace valvemap::proof {

LffcScore ScoreLffcRecord(std::span<const double> t, std::span<const double> desired_angle,
                          std::span<const double> measured_angle, std::span<const char> in_zone,
                          const LffcScoringRules& rules, LffcScoreTrace* trace) {
  const std::size_t n = t.size();
  VALVEMAP_CHECK(n >= 2 && desired_angle.size() == n && measured_angle.size() == n);
  VALVEMAP_CHECK(in_zone.empty() || in_zone.size() == n);
  const double period = t[1] - t[0];
  VALVEMAP_CHECK(period > 0.0);
  const int half = std::max(1, static_cast<int>(std::lround(rules.half_window_s / period)));
  LffcScoreTrace local;
  LffcScoreTrace& tr = trace != nullptr ? *trace : local;
  tr.desired_rad_s = CentredSlope(desired_angle, period, half);
  tr.measured_rad_s = CentredSlope(measured_angle, period, half);
  tr.rsre_pct.assign(n, 0.0);
  tr.evaluated.assign(n, 0);
  double peak = 0.0;
  for (const double w : tr.desired_rad_s) peak = std::max(peak, std::abs(w));

  LffcScore s;
  double sum = 0.0;
  int zone_periods = 0;
  // The slope's window stays inside the record: samples k with k - half >= 0 and k + half < n.
  for (std::size_t k = static_cast<std::size_t>(half); k + static_cast<std::size_t>(half) < n; ++k) {
    const double wd = tr.desired_rad_s[k];
    // An arm that reached an end stop early (it ran fast) is not tracking anything any more.
    const bool off_stops = measured_angle[k] > rules.theta_min_rad + rules.end_margin_rad &&
                           measured_angle[k] < rules.theta_max_rad - rules.end_margin_rad;
    const bool evaluated =
        t[k] - t[0] >= rules.transient_s && off_stops && std::abs(wd) >= rules.near_null_fraction * peak && wd != 0.0;
    if (!evaluated) continue;
    const double rsre = 100.0 * std::abs(tr.measured_rad_s[k] - wd) / std::abs(wd);
    tr.rsre_pct[k] = rsre;
    tr.evaluated[k] = 1;
    sum += rsre;
    s.max_rsre_pct = std::max(s.max_rsre_pct, rsre);
    if (!in_zone.empty()) zone_periods += in_zone[k] != 0;
    ++s.evaluated_periods;
  }
  if (s.evaluated_periods > 0) {
    s.mean_rsre_pct = sum / s.evaluated_periods;
    s.in_zone_fraction = static_cast<double>(zone_periods) / s.evaluated_periods;
  }
  s.in_zone = s.evaluated_periods > 0 && s.in_zone_fraction >= rules.in_zone_fraction;
  // Drift: mean angle error over the last drift window (the RVDT's noise averaged out).
  const std::size_t tail =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(rules.drift_window_s / period)), 1, n);
  for (std::size_t k = n - tail; k < n; ++k) {
    s.drift_rad += (measured_angle[k] - desired_angle[k]) / static_cast<double>(tail);
  }
  for (std::size_t k = 0; k < n; ++k) {
    s.tip_error_m = std::max(
        s.tip_error_m, rules.tip_link_length_m * std::abs(std::sin(measured_angle[k]) - std::sin(desired_angle[k])));
  }
  return s;
}

}  // namespace valvemap::proof

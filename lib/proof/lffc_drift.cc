#include "proof/lffc_drift.h"

#include <algorithm>

#include "proof/online_map_adaptation.h"

namespace valvemap::proof {

Expected<void> LffcDriftOptions::Validate() const {
  if (!(drift.change > -1.0 && drift.change < 1.0)) return UsageError("--drift-change: expected a fraction in (-1, 1)");
  if (!(drift.ramp_s > 0.0)) return UsageError("--drift-ramp-s: expected a positive time");
  if (velocity_half_window < 1) return UsageError("velocity half window: expected >= 1 period");
  return adaptation.Validate();
}

LffcDriftSummary SummariseDrift(const std::vector<LffcDriftCase>& cases) {
  LffcDriftSummary s;
  for (const LffcDriftCase& c : cases) {
    if (!c.fixed.in_zone || !c.adapted.in_zone) continue;
    ++s.in_zone;
    s.fixed_within += c.fixed.mean_rsre_pct <= thesis::kInZoneRsreBound_pct;
    s.adapted_within += c.adapted.mean_rsre_pct <= thesis::kInZoneRsreBound_pct;
    s.fixed_worst_pct = std::max(s.fixed_worst_pct, c.fixed.mean_rsre_pct);
    s.adapted_worst_pct = std::max(s.adapted_worst_pct, c.adapted.mean_rsre_pct);
    s.fixed_mean_pct += c.fixed.mean_rsre_pct;
    s.adapted_mean_pct += c.adapted.mean_rsre_pct;
  }
  if (s.in_zone > 0) {
    s.fixed_mean_pct /= s.in_zone;
    s.adapted_mean_pct /= s.in_zone;
  }
  return s;
}

Expected<std::vector<LffcDriftCase>> RunLffcDriftMatrix(const sim::Rig& rig,
                                                        const vm_feedforward_controller& controller,
                                                        const std::vector<LffcCase>& cases, const LffcOptions& options,
                                                        const LffcDriftOptions& drift) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (Expected<void> valid = drift.Validate(); !valid) return std::unexpected(valid.error());
  Expected<OnlineMapAdaptation> adaptation = OnlineMapAdaptation::Make(
      controller, drift.adaptation, rig.integration.control_period_s, drift.velocity_half_window);
  if (!adaptation) return std::unexpected(adaptation.error());
  std::vector<LffcDriftCase> results;
  LffcSession fixed{drift.drift, 0.0, nullptr};
  LffcSession adapted{drift.drift, 0.0, &*adaptation};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].group != LffcGroup::kConstantVelocity) continue;
    LffcDriftCase r;
    r.spec = cases[i];
    r.start_s = fixed.start_s;
    const std::array<std::uint32_t, 2> before = adaptation->updates();
    const LffcResult without = RunLffcCase(rig, controller, cases[i], options, i, &fixed);
    const LffcResult with = RunLffcCase(rig, controller, cases[i], options, i, &adapted);
    r.fixed = without;
    r.adapted = with;
    // Both runs last the case's periods: the session's clock moves on by that.
    const double duration = static_cast<double>(without.trace.t_s.size()) * rig.integration.control_period_s;
    r.end_s = r.start_s + duration;
    r.flow_gain_start = drift.drift.Factor(r.start_s);
    r.flow_gain_end = drift.drift.Factor(r.end_s);
    const std::array<std::uint32_t, 2> after = adaptation->updates();
    r.updates = {after[0] - before[0], after[1] - before[1]};
    r.ratios_in = adaptation->ratios(0);
    r.ratios_out = adaptation->ratios(1);
    fixed.start_s = adapted.start_s = r.end_s;
    results.push_back(r);
  }
  return results;
}

}  // namespace valvemap::proof

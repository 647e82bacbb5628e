#include "proof/recorded_run_scores.h"

#include <cmath>

#include "base/number_text.h"
#include "proof/thesis_results.h"

namespace valvemap::proof {
namespace {

// Relative deviation of a sampling interval from the first one still called uniform (a log's
// printed times round their last digit).
constexpr double kUniformSampling = 1e-6;

}  // namespace

Expected<RecordedLffcScore> ScoreRecordedLffcRun(const Recording& recording, const LffcScoringRules& rules) {
  const std::span<const double> t = recording.Values(Role::kTime);
  const std::span<const double> desired = recording.Values(Role::kDesiredAngle);
  const std::span<const double> measured = recording.Values(Role::kAngle);
  VALVEMAP_CHECK(!t.empty() && desired.size() == t.size() && measured.size() == t.size());
  RecordedLffcScore r;
  r.source = recording.source;
  r.rows = t.size();
  const std::size_t window =
      2 * static_cast<std::size_t>(std::lround(rules.half_window_s / (t.size() > 1 ? t[1] - t[0] : 1.0))) + 1;
  if (t.size() < 2 || t.size() < window) {
    return BadInput(recording.source + ": expected at least " + Printf("%.1f", 2 * rules.half_window_s) +
                    " s of samples (the velocity filter's window), got " + std::to_string(t.size()) + " rows");
  }
  r.period_s = t[1] - t[0];
  for (std::size_t k = 2; k < t.size(); ++k) {
    if (std::abs((t[k] - t[k - 1]) - r.period_s) > kUniformSampling * r.period_s) {
      return BadInput(recording.CellLocation(k, Role::kTime) + ": expected uniform sampling every " +
                      Printf("%g", r.period_s) + " s, got a step of " + Printf("%g", t[k] - t[k - 1]) + " s");
    }
  }
  std::vector<char> in_zone;
  for (const Column& column : recording.columns) {
    if (column.name != "in_zone") continue;
    r.zone_recorded = true;
    for (const double v : column.values) in_zone.push_back(static_cast<char>(v != 0.0));
  }
  r.score = ScoreLffcRecord(t, desired, measured, in_zone, rules);
  return r;
}

Expected<RecordedStepScore> ScoreRecordedStep(const Recording& recording) {
  const std::span<const double> t = recording.Values(Role::kTime);
  const std::span<const double> command = recording.Values(Role::kSpoolCommand);
  const std::span<const double> position = recording.Values(Role::kSpool);
  VALVEMAP_CHECK(command.size() == t.size() && position.size() == t.size());
  const std::optional<CommandStep> step = FindCommandStep(t, command);
  if (!step) return BadInput(recording.source + ": expected a step in the spool command (x_cmd never changes)");
  RecordedStepScore r;
  r.source = recording.source;
  r.step_m = step->step;
  r.step_time_s = step->time_s;
  r.metrics = *MeasureCommandedStep(t, command, position);
  return r;
}

std::string RecordedLffcTable(const std::vector<RecordedLffcScore>& runs, const LffcScoringRules& rules) {
  std::string t =
      "LFFC figures of recorded runs (the rules of valvesim lffc: velocity = centred slope over " +
      Printf("%.1f", 2 * rules.half_window_s) + " s of theta and theta_d,\n%RSRE = 100 |w - w_d| / |w_d| " +
      Printf("after the first %.2f s, off the stops, where |w_d| >= %.0f %% of its peak; tip link %.2f m)\n\n",
             rules.transient_s, 100.0 * rules.near_null_fraction, rules.tip_link_length_m);
  t += Printf("%-40s %10s %10s %8s %5s %10s %10s\n", "run", "mean", "max", "in zone", "zone", "drift", "tip error");
  t += Printf("%-40s %10s %10s %8s %5s %10s %10s\n", "", "[%RSRE]", "[%RSRE]", "[%]", "", "[deg]", "[cm]");
  for (const RecordedLffcScore& r : runs) {
    const LffcScore& s = r.score;
    t += Printf("%-40s %10.2f %10.2f %8s %5s %+10.2f %10.1f\n", r.source.c_str(), s.mean_rsre_pct, s.max_rsre_pct,
                r.zone_recorded ? Printf("%.1f", 100.0 * s.in_zone_fraction).c_str() : "-",
                r.zone_recorded ? (s.in_zone ? "yes" : "OUT") : "-", s.drift_rad / thesis::kDegree_rad,
                100.0 * s.tip_error_m);
  }
  return t;
}

nlohmann::ordered_json RecordedLffcJson(const std::vector<RecordedLffcScore>& runs, const LffcScoringRules& rules) {
  nlohmann::ordered_json d;
  d["tip_link_length_m"] = rules.tip_link_length_m;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const RecordedLffcScore& r : runs) {
    const LffcScore& s = r.score;
    nlohmann::ordered_json j;
    j["file"] = r.source;
    j["rows"] = r.rows;
    j["mean_rsre_pct"] = s.mean_rsre_pct;
    j["max_rsre_pct"] = s.max_rsre_pct;
    j["evaluated_s"] = s.evaluated_periods * r.period_s;
    if (r.zone_recorded) {
      j["in_zone_fraction"] = s.in_zone_fraction;
      j["in_zone"] = s.in_zone;
    }
    j["drift_deg"] = s.drift_rad / thesis::kDegree_rad;
    j["tip_error_m"] = s.tip_error_m;
    list.push_back(j);
  }
  d["runs"] = list;
  return d;
}

std::string RecordedStepTable(const std::vector<RecordedStepScore>& runs) {
  std::string t = "spool-step figures of recorded runs: rise 10-90 % of the final value, settling to +-2 %\n\n";
  t += Printf("%-40s %9s %9s %10s %10s %10s %10s\n", "run", "step", "at", "rise", "overshoot", "ss error", "settling");
  t += Printf("%-40s %9s %9s %10s %10s %10s %10s\n", "", "[mm]", "[s]", "[s]", "[%]", "[%]", "[s]");
  for (const RecordedStepScore& r : runs) {
    const StepMetrics& m = r.metrics;
    t += Printf("%-40s %9.3f %9.3f %10s %10.2f %10.2f %10.3f\n", r.source.c_str(), r.step_m * 1e3, r.step_time_s,
                m.rose ? Printf("%.3f", m.rise_time_s).c_str() : "never", m.overshoot_pct, m.steady_state_error_pct,
                m.settling_time_s);
  }
  return t;
}

nlohmann::ordered_json RecordedStepJson(const std::vector<RecordedStepScore>& runs) {
  nlohmann::ordered_json d;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const RecordedStepScore& r : runs) {
    const StepMetrics& m = r.metrics;
    list.push_back({{"file", r.source},
                    {"step_m", r.step_m},
                    {"step_time_s", r.step_time_s},
                    {"rise_time_s", m.rise_time_s},
                    {"rose", m.rose},
                    {"overshoot_pct", m.overshoot_pct},
                    {"steady_state_error_pct", m.steady_state_error_pct},
                    {"settling_time_s", m.settling_time_s}});
  }
  d["runs"] = list;
  return d;
}

}  // namespace valvemap::proof

#include "zone/zone_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "orifice/flow_metrics.h"

namespace valvemap {
namespace {

double CappedRsre(double measured, double estimated) {
  return std::min(RootSquaredRelativeError_pct(measured, estimated), kMaxSampleRsrePercent);
}

// Nearest-rank percentile of `values` (non-empty; reorders them).
double Percentile(std::vector<double>& values, double fraction) {
  const auto rank = static_cast<std::ptrdiff_t>(std::ceil(fraction * static_cast<double>(values.size()))) - 1;
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[static_cast<std::size_t>(rank)];
}

RunCheck CheckStaticRun(const ZoneRun& run, const ZoneOptions& options) {
  RunCheck check;
  check.source = run.source;
  std::array<std::vector<double>, 2> coordinates;
  std::vector<double> errors;
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (!run.usable[i]) continue;
    const auto point = ZonePoint(options.axes, run.x_m[i], run.dp_Pa[i], run.q_measured_m3_per_s[i]);
    coordinates[0].push_back(point[0]);
    coordinates[1].push_back(point[1]);
    errors.push_back(CappedRsre(run.q_measured_m3_per_s[i], run.q_estimated_m3_per_s[i]));
  }
  check.samples = errors.size();
  for (int k = 0; k < 2; ++k) {
    check.min[k] = Percentile(coordinates[k], kRunRangeLow);
    check.max[k] = Percentile(coordinates[k], kRunRangeHigh);
  }
  double sum = 0.0;
  for (const double e : errors) sum += e;
  check.mean_percent = sum / static_cast<double>(errors.size());
  check.p95_percent = Percentile(errors, 0.95);
  const double statistic = options.statistic == ZoneStatistic::kMean ? check.mean_percent : check.p95_percent;
  check.pass = statistic <= options.threshold_percent;
  return check;
}

Expected<DynamicCheck> CheckDynamicRun(const ZoneRun& run, const ZoneMap& map, const ZoneOptions& options) {
  const Expected<double> period = UniformSamplePeriod(run.t_s, run.source);
  if (!period) return std::unexpected(period.error());
  Expected<DelayEstimate> delay =
      EstimateDelay(run.q_estimated_m3_per_s, run.q_measured_m3_per_s, *period, options.max_delay_s);
  if (!delay) {
    return BadInput(run.source + ": dynamic check: " + delay.error().message);
  }
  DynamicCheck check;
  check.source = run.source;
  check.delay = *delay;
  // The measured flow advanced by the delay lines up with the estimate at the valve.
  const std::vector<double> aligned = AdvanceBySamples(run.q_measured_m3_per_s, delay->lag_samples);
  std::vector<double> errors;
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (!run.usable[i] || !(aligned[i] > 0.0)) continue;
    const auto point = ZonePoint(options.axes, run.x_m[i], run.dp_Pa[i], aligned[i]);
    if (!map.Contains(point[0], point[1])) continue;
    errors.push_back(CappedRsre(aligned[i], run.q_estimated_m3_per_s[i]));
  }
  check.samples_in_zone = errors.size();
  if (errors.empty()) return check;
  double sum = 0.0;
  for (const double e : errors) sum += e;
  const double mean = sum / static_cast<double>(errors.size());
  check.mean_percent = mean;
  if (errors.size() >= 2) {
    double squares = 0.0;
    for (const double e : errors) squares += (e - mean) * (e - mean);
    check.std_percent = std::sqrt(squares / static_cast<double>(errors.size() - 1));
  }
  check.pass = mean <= options.threshold_percent;
  return check;
}

}  // namespace

std::optional<double> ZoneAnalysis::MedianDelay() const {
  if (dynamic.empty()) return std::nullopt;
  std::vector<double> delays;
  for (const DynamicCheck& check : dynamic) delays.push_back(check.delay.delay_s);
  std::sort(delays.begin(), delays.end());
  const std::size_t middle = delays.size() / 2;
  return delays.size() % 2 == 1 ? delays[middle] : 0.5 * (delays[middle - 1] + delays[middle]);
}

std::array<double, 2> ZonePoint(ZoneAxes axes, double x_m, double dp_Pa, double q_m3_per_s) {
  return axes == ZoneAxes::kPressureFlow ? std::array<double, 2>{dp_Pa, q_m3_per_s} : std::array<double, 2>{x_m, dp_Pa};
}

Expected<ZoneAnalysis> AnalyseZone(const std::vector<ZoneRun>& runs, const ZoneOptions& options) {
  std::vector<double> a;
  std::vector<double> b;
  std::vector<double> rsre;
  ZoneAnalysis analysis;
  analysis.options = options;
  for (const ZoneRun& run : runs) {
    if (run.dynamic) continue;
    if (std::none_of(run.usable.begin(), run.usable.end(), [](bool usable) { return usable; })) {
      analysis.skipped.push_back(run.source);
      continue;
    }
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (!run.usable[i]) continue;
      const auto point = ZonePoint(options.axes, run.x_m[i], run.dp_Pa[i], run.q_measured_m3_per_s[i]);
      a.push_back(point[0]);
      b.push_back(point[1]);
      rsre.push_back(CappedRsre(run.q_measured_m3_per_s[i], run.q_estimated_m3_per_s[i]));
    }
    analysis.runs.push_back(CheckStaticRun(run, options));
  }
  if (a.empty()) {
    return BadInput(
        "expected at least one static recording (held spool and pressure) to map the "
        "zone; all " +
        std::to_string(runs.size()) + " are time-varying");
  }
  analysis.map = BuildZoneMap(a, b, rsre, options);
  for (const ZoneRun& run : runs) {
    if (!run.dynamic) continue;
    Expected<DynamicCheck> check = CheckDynamicRun(run, analysis.map, options);
    if (!check) return std::unexpected(check.error());
    analysis.dynamic.push_back(std::move(*check));
  }
  return analysis;
}

}  // namespace valvemap

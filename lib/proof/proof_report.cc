#include "proof/proof_report.h"

#include <cmath>
#include <filesystem>

#include "base/number_text.h"
#include "log/csv_writer.h"
#include "plot/plot.h"
#include "proof/angular_velocity.h"

namespace valvemap::proof {
namespace {

Expected<void> MakeDirectory(const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput(directory + ": cannot create the directory: " + error.message());
  return {};
}

// Counts of the target (the closed-loop and regression acceptance): in-zone constant-velocity cases at or under 10 %,
// sinusoids at or under the thesis's figure.
struct LffcSummary {
  int in_zone = 0, in_zone_ok = 0, sines = 0, sines_ok = 0;
};

// The preview of the first case with `reference`, 0 when none runs it.
double PreviewOf(const std::vector<LffcResult>& results, ReferenceModel reference) {
  for (const LffcResult& r : results) {
    if (r.spec.reference == reference) return r.preview_s;
  }
  return 0.0;
}

LffcSummary Summarise(const std::vector<LffcResult>& results) {
  LffcSummary s;
  for (const LffcResult& r : results) {
    if (r.spec.group == LffcGroup::kSinusoid && r.spec.thesis_pct) {
      ++s.sines;
      if (r.mean_rsre_pct <= *r.spec.thesis_pct) ++s.sines_ok;
    }
    if (r.spec.group == LffcGroup::kConstantVelocity && r.in_zone) {
      ++s.in_zone;
      if (r.mean_rsre_pct <= thesis::kInZoneRsreBound_pct) ++s.in_zone_ok;
    }
  }
  return s;
}

// Writes `chart` as <directory>/<stem>.png and records the path.
Expected<void> WriteChart(const plot::Chart& chart, const std::string& directory, const std::string& stem,
                          std::vector<std::string>& paths) {
  const std::string path = (std::filesystem::path(directory) / (stem + ".png")).string();
  if (Expected<void> written = plot::WriteChartPng(chart, path); !written) return written;
  paths.push_back(path);
  return {};
}

}  // namespace

std::string LffcTable(const std::vector<LffcResult>& results, const LffcOptions& options) {
  std::string t;
  t += Printf("LFFC on the virtual rig (runtime vm_feedforward_step, 1 ms), oil %.1f degC, seed %llu\n",
              options.temperature_degC, static_cast<unsigned long long>(options.seed));
  t += results.empty() || !options.preview
           ? std::string("preview: none (the thesis's controller)\n")
           : Printf("preview: the desired velocity %.1f ms ahead (the reference model's lag; eq 5.11 cases: %.1f ms)\n",
                    1e3 * PreviewOf(results, ReferenceModel::kDesigned),
                    1e3 * PreviewOf(results, ReferenceModel::kEq511));
  if (!results.empty() && options.preview) {
    t += results.front().reversal_lead_s > 0.0
             ? Printf(
                   "reversal: the spool sent across the overlap %.1f ms ahead of a reversal (half its crossing at "
                   "the slew rate); \"no preview\": neither\n",
                   1e3 * results.front().reversal_lead_s)
             : std::string("reversal: no lead (--no-reversal-lead, or no slew rate in the controller document)\n");
  }
  t += "velocity (measured and desired): centred least-squares slope of the angle over 0.2 s;\n"
       "%RSRE = 100 |w - w_d| / |w_d|; "
       "evaluated after the first " +
       Printf("%.2f", options.transient_s) +
       " s and off the end stops, sinusoids where |w_d| >= " + Printf("%.0f", 100.0 * options.near_null_fraction) +
       " % of the peak; in zone: >= " + Printf("%.0f", 100.0 * options.in_zone_fraction) +
       " % of the evaluated periods\n\n";
  t += Printf("%-24s %-8s %-10s %10s %10s %8s %5s %10s %12s\n", "case", "Ps", "reference", "mean", "max", "in zone",
              "zone", "thesis", "no preview");
  t += Printf("%-24s %-8s %-10s %10s %10s %8s %5s %10s %12s\n", "", "[MPa]", "model", "[%RSRE]", "[%RSRE]", "[%]", "",
              "[%RSRE]", "mean [%RSRE]");
  for (const LffcResult& r : results) {
    const LffcCase& c = r.spec;
    const std::string thesis =
        c.thesis_pct                              ? Printf("%.2f", *c.thesis_pct)
        : c.group == LffcGroup::kConstantVelocity ? Printf("<= %.0f", thesis::kInZoneRsreBound_pct)
        : c.group == LffcGroup::kVaryingSupply    ? Printf("max <~ %.0f", thesis::kVaryingSupplyPeakRsre_pct)
                                                  : std::string("-");
    const std::string ps = c.supply_swing_Pa != 0.0 ? Printf("%.2f-%.2f", (c.supply_Pa - c.supply_swing_Pa) * 1e-6,
                                                             (c.supply_Pa + c.supply_swing_Pa) * 1e-6)
                                                    : Printf("%.2f", c.supply_Pa * 1e-6);
    const std::string no_preview =
        r.without_preview ? Printf("%.2f", r.without_preview->mean_rsre_pct) : std::string("-");
    t += Printf("%-24s %-8s %-10s %10.2f %10.2f %8.1f %5s %10s %12s\n", c.name.c_str(), ps.c_str(),
                c.reference == ReferenceModel::kDesigned ? "designed" : "eq 5.11", r.mean_rsre_pct, r.max_rsre_pct,
                100.0 * r.in_zone_fraction, r.in_zone ? "yes" : "OUT", thesis.c_str(), no_preview.c_str());
    if (c.group == LffcGroup::kSinusoid) {
      t += Printf(
          "%-24s drift after %.0f s %+.2f deg (thesis ~%.0f deg), tip vertical error max %.1f cm "
          "(thesis < %.0f cm, link %.2f m)\n",
          "", r.trace.t_s.back(), r.drift_rad / thesis::kDegree_rad, thesis::kSinusoidDrift_rad / thesis::kDegree_rad,
          100.0 * r.tip_error_m, 100.0 * thesis::kSinusoidTipError_m, options.tip_link_length_m);
      if (r.without_preview) {
        t += Printf("%-24s without preview: drift %+.2f deg, tip vertical error max %.1f cm\n", "",
                    r.without_preview->drift_rad / thesis::kDegree_rad, 100.0 * r.without_preview->tip_error_m);
      }
    }
  }
  const LffcSummary s = Summarise(results);
  t += Printf("\nconstant velocity: %d of %d in-zone cases at or under %.0f %% mean %%RSRE\n", s.in_zone_ok, s.in_zone,
              thesis::kInZoneRsreBound_pct);
  t += Printf("sinusoids: %d of %d at or under the thesis's mean %%RSRE\n", s.sines_ok, s.sines);
  return t;
}

std::string LffcDriftTable(const std::vector<LffcDriftCase>& cases, const LffcOptions& options,
                           const LffcDriftOptions& drift) {
  const MapAdaptationOptions& a = drift.adaptation;
  std::string t;
  t += Printf("LFFC on a drifting valve (virtual rig, runtime vm_feedforward_step, 1 ms), oil %.1f degC, seed %llu\n",
              options.temperature_degC, static_cast<unsigned long long>(options.seed));
  t += Printf(
      "drift: flow gain %+.1f %% over %.0f s from the session's start, held after; the cases run back to "
      "back\n",
      100.0 * drift.drift.change, drift.drift.ramp_s);
  t += Printf(
      "adapted: vm_map_update on C1, C2, C4, C5 of each edge (bound %.0f %%, forgetting %.4g, covariance %.3g, "
      "trace <= %.3g, common drift %.3g),\n",
      100.0 * a.bound, a.forgetting, a.covariance_initial, a.covariance_max, a.common_drift);
  t += Printf(
      "  points in zone and steady (%.0f ms within %.0f %%), flow = cylinder LVDT slope over %.0f ms x piston "
      "area; fixed: the exported maps\n\n",
      1e3 * a.steady_window_s, 100.0 * a.steady_tolerance, 1e3 * (2 * drift.velocity_half_window + 1) * 1e-3);
  t += Printf("%-20s %-6s %-13s %-13s %10s %10s %5s %16s\n", "case", "Ps", "session", "flow gain", "fixed", "adapted",
              "zone", "updates in/out");
  t += Printf("%-20s %-6s %-13s %-13s %10s %10s %5s %16s\n", "", "[MPa]", "[s]", "", "[%RSRE]", "[%RSRE]", "", "");
  for (const LffcDriftCase& c : cases) {
    t += Printf("%-20s %-6.2f %5.1f-%-7.1f %5.3f-%-7.3f %10.2f %10.2f %5s %7u/%-8u\n", c.spec.name.c_str(),
                c.spec.supply_Pa * 1e-6, c.start_s, c.end_s, c.flow_gain_start, c.flow_gain_end, c.fixed.mean_rsre_pct,
                c.adapted.mean_rsre_pct, c.fixed.in_zone && c.adapted.in_zone ? "yes" : "OUT", c.updates[0],
                c.updates[1]);
  }
  const LffcDriftSummary s = SummariseDrift(cases);
  t += Printf("\nin-zone constant-velocity cases: %d; at or under %.0f %% mean %%RSRE: %d adapted, %d fixed\n",
              s.in_zone, thesis::kInZoneRsreBound_pct, s.adapted_within, s.fixed_within);
  t += Printf("fixed maps: worst %.2f %%RSRE (%+.2f points over %.0f %%), mean of the cases %.2f %%RSRE\n",
              s.fixed_worst_pct, s.fixed_worst_pct - thesis::kInZoneRsreBound_pct, thesis::kInZoneRsreBound_pct,
              s.fixed_mean_pct);
  t += Printf("adapted maps: worst %.2f %%RSRE, mean of the cases %.2f %%RSRE\n", s.adapted_worst_pct,
              s.adapted_mean_pct);
  return t;
}

nlohmann::ordered_json LffcDriftJson(const std::vector<LffcDriftCase>& cases, const LffcDriftOptions& drift) {
  const MapAdaptationOptions& a = drift.adaptation;
  nlohmann::ordered_json d;
  d["drift"] = {{"change", drift.drift.change}, {"ramp_s", drift.drift.ramp_s}};
  d["adaptation"] = {{"bound", a.bound},
                     {"forgetting", a.forgetting},
                     {"covariance_initial", a.covariance_initial},
                     {"covariance_max", a.covariance_max},
                     {"common_drift", a.common_drift},
                     {"steady_window_s", a.steady_window_s},
                     {"steady_tolerance", a.steady_tolerance},
                     {"velocity_window_s", (2 * drift.velocity_half_window + 1) * 1e-3}};
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const LffcDriftCase& c : cases) {
    list.push_back({{"name", c.spec.name},
                    {"supply_Pa", c.spec.supply_Pa},
                    {"velocity_rad_s", c.spec.velocity_rad_s},
                    {"start_s", c.start_s},
                    {"end_s", c.end_s},
                    {"flow_gain_start", c.flow_gain_start},
                    {"flow_gain_end", c.flow_gain_end},
                    {"mean_rsre_fixed_pct", c.fixed.mean_rsre_pct},
                    {"mean_rsre_adapted_pct", c.adapted.mean_rsre_pct},
                    {"max_rsre_fixed_pct", c.fixed.max_rsre_pct},
                    {"max_rsre_adapted_pct", c.adapted.max_rsre_pct},
                    {"in_zone", c.fixed.in_zone && c.adapted.in_zone},
                    {"updates_meter_in", c.updates[0]},
                    {"updates_meter_out", c.updates[1]},
                    {"ratios_meter_in", c.ratios_in},
                    {"ratios_meter_out", c.ratios_out}});
  }
  d["cases"] = list;
  const LffcDriftSummary s = SummariseDrift(cases);
  d["summary"] = {{"in_zone_cases", s.in_zone},
                  {"adapted_within_10pct", s.adapted_within},
                  {"fixed_within_10pct", s.fixed_within},
                  {"fixed_worst_pct", s.fixed_worst_pct},
                  {"adapted_worst_pct", s.adapted_worst_pct},
                  {"fixed_mean_pct", s.fixed_mean_pct},
                  {"adapted_mean_pct", s.adapted_mean_pct}};
  return d;
}

nlohmann::ordered_json LffcJson(const std::vector<LffcResult>& results, const LffcOptions& options) {
  nlohmann::ordered_json d;
  d["temperature_degC"] = options.temperature_degC;
  d["seed"] = options.seed;
  d["method"] = {
      {"velocity_filter",
       "centred least-squares slope over 0.2 s (every 1 ms period) of the RVDT readings and of "
       "the desired angle"},
      {"preview", options.preview ? "the controller is given the desired velocity preview_s ahead (the lag of the "
                                    "reference model it runs) and reversal_lead_s ahead (the spool sent across "
                                    "the overlap before a reversal; 0: none); the *_no_preview fields: the same "
                                    "case without either"
                                  : "none"},
      {"rsre", "100 |w_measured - w_desired| / |w_desired| per period (eq 3.15, desired as reference)"},
      {"evaluated",
       Printf("after the first %g s; where the filter's window lies inside the record (constant cases "
              "end %g deg short of the far stop); only while the arm is more than that from either "
              "stop; where |w_desired| >= %g of its peak over the record",
              options.transient_s, options.end_margin_rad / thesis::kDegree_rad, options.near_null_fraction)},
      {"in_zone_rule",
       Printf("in_zone when the runtime reports in_zone for >= %g of the evaluated periods", options.in_zone_fraction)},
      {"tip_link_length_m", options.tip_link_length_m}};
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const LffcResult& r : results) {
    const LffcCase& c = r.spec;
    nlohmann::ordered_json j;
    j["name"] = c.name;
    j["group"] = ToString(c.group);
    j["reference_model"] = ToString(c.reference);
    j["supply_Pa"] = c.supply_Pa;
    if (c.supply_swing_Pa != 0.0) {
      j["supply_min_Pa"] = c.supply_Pa - c.supply_swing_Pa;
      j["supply_max_Pa"] = c.supply_Pa + c.supply_swing_Pa;
      j["supply_period_s"] = c.supply_period_s;
    }
    if (c.group == LffcGroup::kSinusoid) {
      j["amplitude_rad"] = c.amplitude_rad;
      j["frequency_Hz"] = c.frequency_Hz;
    } else {
      j["velocity_rad_s"] = c.velocity_rad_s;
    }
    j["mean_rsre_pct"] = r.mean_rsre_pct;
    j["max_rsre_pct"] = r.max_rsre_pct;
    j["evaluated_s"] = r.evaluated_periods * (r.trace.t_s.size() > 1 ? r.trace.t_s[1] - r.trace.t_s[0] : 0.0);
    j["in_zone_fraction"] = r.in_zone_fraction;
    j["in_zone"] = r.in_zone;
    if (c.thesis_pct) j["thesis_pct"] = *c.thesis_pct;
    if (c.group == LffcGroup::kSinusoid) {
      j["drift_deg"] = r.drift_rad / thesis::kDegree_rad;
      j["tip_error_m"] = r.tip_error_m;
    }
    j["preview_s"] = r.preview_s;
    j["reversal_lead_s"] = r.reversal_lead_s;
    if (r.without_preview) {
      const LffcScore& w = *r.without_preview;
      j["mean_rsre_no_preview_pct"] = w.mean_rsre_pct;
      j["max_rsre_no_preview_pct"] = w.max_rsre_pct;
      j["in_zone_fraction_no_preview"] = w.in_zone_fraction;
      if (c.group == LffcGroup::kSinusoid) {
        j["drift_no_preview_deg"] = w.drift_rad / thesis::kDegree_rad;
        j["tip_error_no_preview_m"] = w.tip_error_m;
      }
    }
    cases.push_back(j);
  }
  d["cases"] = cases;
  const LffcSummary s = Summarise(results);
  d["summary"] = {{"in_zone_cases", s.in_zone},
                  {"in_zone_within_10pct", s.in_zone_ok},
                  {"sinusoids", s.sines},
                  {"sinusoids_within_thesis", s.sines_ok}};
  return d;
}

Expected<std::vector<std::string>> WriteLffcPlots(const std::vector<LffcResult>& results,
                                                  const std::string& directory) {
  if (Expected<void> made = MakeDirectory(directory); !made) return std::unexpected(made.error());
  std::vector<std::string> paths;
  for (const LffcResult& r : results) {
    plot::Chart chart{.title = r.spec.name + Printf(": mean %.2f %%RSRE", r.mean_rsre_pct),
                      .x_axis = {"time t", "s"},
                      .y_axis = {"angular velocity", "rad/s"}};
    // The slope's window is truncated within half a window of either end: not drawn.
    const std::size_t n = r.trace.t_s.size();
    const double period = n > 1 ? r.trace.t_s[1] - r.trace.t_s[0] : 1.0;
    const std::size_t half = static_cast<std::size_t>(std::lround(kVelocityHalfWindow_s / period));
    std::vector<double> measured(n, std::nan("")), evaluated(n, std::nan(""));
    for (std::size_t k = half; k + half < n; ++k) measured[k] = r.trace.measured_rad_s[k];
    for (std::size_t k = 0; k < n; ++k) {
      if (r.trace.evaluated[k]) evaluated[k] = r.trace.measured_rad_s[k];
    }
    chart.series.push_back({.label = "desired", .x = r.trace.t_s, .y = r.trace.desired_rad_s, .color = plot::kBlack});
    chart.series.push_back({.label = "measured (RVDT, 0.2 s slope)",
                            .x = r.trace.t_s,
                            .y = measured,
                            .color = plot::kSkyBlue,
                            .line_width = 1});
    chart.series.push_back({.label = "evaluated", .x = r.trace.t_s, .y = evaluated, .color = plot::kVermillion});
    if (Expected<void> written = WriteChart(chart, directory, "lffc_" + r.spec.name, paths); !written) {
      return std::unexpected(written.error());
    }
  }
  return paths;
}

Expected<std::vector<std::string>> WriteLffcRecordings(const std::vector<LffcResult>& results,
                                                       const std::string& directory) {
  if (Expected<void> made = MakeDirectory(directory); !made) return std::unexpected(made.error());
  std::vector<std::string> paths;
  for (const LffcResult& r : results) {
    const LffcTrace& tr = r.trace;
    const auto flags = [](const std::vector<char>& v) { return std::vector<double>(v.begin(), v.end()); };
    const std::vector<OutputColumn> columns = {
        // What `valvesim score-lffc` reads the figures from, round-trip exact (17 digits, rad).
        {"t", "s", tr.t_s, 17},
        {"theta_d", "rad", tr.desired_angle_rad, 17},
        {"theta", "rad", tr.measured_angle_rad, 17},
        {"w_d", "rad/s", tr.desired_rad_s, 7},
        {"w", "rad/s", tr.measured_rad_s, 7},
        {"ps", "MPa", tr.supply_Pa, 7},
        {"p1", "MPa", tr.blank_Pa, 7},
        {"dp", "MPa", tr.dp_Pa, 7},
        {"q_d", "L/min", tr.flow_desired_m3_per_s, 7},
        {"x_cmd", "mm", tr.spool_command_m, 7},
        {"x", "mm", tr.spool_m, 7},
        {"in_zone", "", flags(tr.in_zone), 1},
        {"evaluated", "", flags(tr.evaluated), 1},
        {"rsre_pct", "", tr.rsre_pct, 6}};
    const std::string path = (std::filesystem::path(directory) / ("lffc_" + r.spec.name + ".csv")).string();
    const std::vector<std::pair<std::string, std::string>> metadata = {
        {"case", r.spec.name},
        {"group", ToString(r.spec.group)},
        {"preview_s", Printf("%.17g", r.preview_s)},
        {"reversal_lead_s", Printf("%.17g", r.reversal_lead_s)}};
    if (Expected<void> written = WriteRecording(path, metadata, columns); !written) {
      return std::unexpected(written.error());
    }
    paths.push_back(path);
  }
  return paths;
}

std::string MrcStepTable(const MrcStepSummary& summary, const MrcStepOptions& options) {
  std::string t = Printf(
      "MRC spool steps on the virtual rig (runtime vm_spool_controller, ports blocked), oil %.1f degC, "
      "seed %llu\nfigures of the true spool position; rise 10-90 %% of the final value, "
      "settling to +-2 %%\n\n",
      options.temperature_degC, static_cast<unsigned long long>(options.seed));
  t += Printf("%-18s %9s %9s %10s %10s %10s %10s %10s\n", "case", "step", "Ps", "rise", "overshoot", "ss error",
              "settling", "ref. rise");
  t += Printf("%-18s %9s %9s %10s %10s %10s %10s %10s\n", "", "[mm]", "[MPa]", "[s]", "[%]", "[%]", "[s]", "[s]");
  for (const MrcStepCase& c : summary.cases) {
    const StepMetrics& m = c.result.spool;
    t += Printf("%-18s %9.2f %9.2f %10s %10.2f %10.2f %10.3f %10.3f\n", c.name.c_str(), c.step_m * 1e3,
                c.supply_Pa * 1e-6, m.rose ? Printf("%.3f", m.rise_time_s).c_str() : "never", m.overshoot_pct,
                m.steady_state_error_pct, m.settling_time_s, c.result.reference.rise_time_s);
  }
  t += "\nrise-time spread across supply pressures (thesis < " + Printf("%.1f", thesis::kMrcRiseTimeSpread_s) +
       " s, no overshoot, steady state ~" + Printf("%.0f", 100.0 * thesis::kMrcSteadyStateRatio) + " %):\n";
  for (std::size_t i = 0; i < summary.rise_time_spread_s.size(); ++i) {
    t += Printf("  %.2f mm: %.3f s\n", options.steps_m[i] * 1e3, summary.rise_time_spread_s[i]);
  }
  return t;
}

nlohmann::ordered_json MrcStepJson(const MrcStepSummary& summary, const MrcStepOptions& options) {
  nlohmann::ordered_json d;
  d["temperature_degC"] = options.temperature_degC;
  d["seed"] = options.seed;
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const MrcStepCase& c : summary.cases) {
    const StepMetrics& m = c.result.spool;
    const double period = c.result.trace.t_s.size() > 1 ? c.result.trace.t_s[1] - c.result.trace.t_s[0] : 0.0;
    cases.push_back({{"name", c.name},
                     {"step_m", c.step_m},
                     {"supply_Pa", c.supply_Pa},
                     {"rise_time_s", m.rise_time_s},
                     {"rose", m.rose},
                     {"overshoot_pct", m.overshoot_pct},
                     {"steady_state_error_pct", m.steady_state_error_pct},
                     {"settling_time_s", m.settling_time_s},
                     {"reference_rise_time_s", c.result.reference.rise_time_s},
                     {"saturated_s", c.result.saturated_periods * period}});
  }
  d["cases"] = cases;
  nlohmann::ordered_json spread = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < summary.rise_time_spread_s.size(); ++i) {
    spread.push_back({{"step_m", options.steps_m[i]}, {"spread_s", summary.rise_time_spread_s[i]}});
  }
  d["rise_time_spread_s"] = spread;
  return d;
}

Expected<std::vector<std::string>> WriteMrcStepPlots(const MrcStepSummary& summary, const std::string& directory) {
  if (Expected<void> made = MakeDirectory(directory); !made) return std::unexpected(made.error());
  std::vector<std::string> paths;
  for (const MrcStepCase& c : summary.cases) {
    const SpoolStepTrace& tr = c.result.trace;
    plot::Chart chart{.title = "MRC spool step " + c.name, .x_axis = {"time t", "s"}, .y_axis = {"spool x", "mm", 1e3}};
    chart.series.push_back({.label = "command", .x = tr.t_s, .y = tr.command_m, .color = plot::kBlack});
    chart.series.push_back({.label = "reference model", .x = tr.t_s, .y = tr.reference_m, .color = plot::kVermillion});
    chart.series.push_back({.label = "spool (LVDT)", .x = tr.t_s, .y = tr.measured_m, .color = plot::kBlue});
    if (Expected<void> written = WriteChart(chart, directory, "mrc_step_" + c.name, paths); !written) {
      return std::unexpected(written.error());
    }
  }
  return paths;
}

Expected<std::vector<std::string>> WriteMrcStepRecordings(const MrcStepSummary& summary, const std::string& directory) {
  if (Expected<void> made = MakeDirectory(directory); !made) return std::unexpected(made.error());
  std::vector<std::string> paths;
  for (const MrcStepCase& c : summary.cases) {
    const SpoolStepTrace& tr = c.result.trace;
    const std::vector<OutputColumn> columns = {{"t", "s", tr.t_s, 17},
                                               {"x_cmd", "m", tr.command_m, 17},
                                               {"x", "m", tr.true_m, 17},
                                               {"x_ref", "mm", tr.reference_m, 7},
                                               {"lvdt_reading", "mm", tr.measured_m, 7},
                                               {"v", "V", tr.voltage_V, 7}};
    const std::string path = (std::filesystem::path(directory) / ("mrc_step_" + c.name + ".csv")).string();
    if (Expected<void> written = WriteRecording(path, {{"case", c.name}}, columns); !written) {
      return std::unexpected(written.error());
    }
    paths.push_back(path);
  }
  return paths;
}

}  // namespace valvemap::proof

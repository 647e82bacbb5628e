#include "datasheet/datasheet_report.h"

#include <iomanip>
#include <sstream>
#include <vector>

#include "base/json_document.h"
#include "base/number_text.h"
#include "datasheet/thesis_valve.h"
#include "stage/thesis_parameters.h"

namespace valvemap::datasheet {
namespace {

constexpr double kLpm = 1.0 / 60000.0;  // m^3/s per L/min
constexpr double kMPa = 1e6;
constexpr double kMm = 1e-3;

double Percent(double value, double of) { return 100.0 * value / of; }

nlohmann::ordered_json CurveToJson(const std::vector<CurvePoint>& curve, const char* value_name) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const CurvePoint& p : curve) {
    points.push_back(
        {{"command_V", p.command_V}, {"spool_m", p.spool_m}, {value_name, p.value}, {"direction", p.direction}});
  }
  return points;
}

// One table row: figure, value with its unit, and the thesis's value when it has one.
struct Row {
  std::string figure, value, thesis;
};

}  // namespace

nlohmann::ordered_json DatasheetToJson(const Datasheet& d) {
  nlohmann::ordered_json doc;
  doc["schema"] = SchemaName("datasheet", 1);
  doc["rated"] = {{"pressure_drop_Pa", d.rated_drop_Pa}, {"command_V", d.rated_command_V}};
  if (d.flow) {
    const FlowFigures& f = *d.flow;
    nlohmann::ordered_json flow = {{"valve_drop_Pa", f.valve_drop_Pa},
                                   {"rated_flow_m3_per_s", f.rated_flow_m3_per_s},
                                   {"rated_flow_negative_m3_per_s", f.rated_flow_negative_m3_per_s},
                                   {"flow_gain_positive_m3_per_s_V", f.command_line_positive.slope},
                                   {"flow_gain_negative_m3_per_s_V", f.command_line_negative.slope},
                                   {"linearity_pct", f.linearity_pct},
                                   {"symmetry_pct", f.symmetry_pct},
                                   {"hysteresis_V", f.hysteresis_V},
                                   {"hysteresis_pct", Percent(f.hysteresis_V, d.rated_command_V)},
                                   {"deadband_command_V", f.deadband_command_V},
                                   {"deadband_command_pct", Percent(f.deadband_command_V, d.rated_command_V)},
                                   {"flow_edge_spool_m", f.flow_edge_spool_m}};
    if (f.pilot_hysteresis_V) {
      flow["pilot_hysteresis_V"] = *f.pilot_hysteresis_V;
      flow["pilot_hysteresis_pct_of_linear_range"] =
          Percent(*f.pilot_hysteresis_V, valvemap::thesis::kPrimaryLinearRange_V);
    }
    flow["curve"] = CurveToJson(f.curve, "flow_m3_per_s");
    doc["flow"] = flow;
  }
  if (d.pressure_gain) {
    const PressureGainFigures& g = *d.pressure_gain;
    nlohmann::ordered_json gain = {{"valve_drop_Pa", g.valve_drop_Pa}, {"gain_Pa_per_m", g.gain_Pa_per_m},
                                   {"gain_Pa_per_V", g.gain_Pa_per_V}, {"overlap_m", g.overlap_m},
                                   {"overlap_V", g.overlap_V},         {"null_spool_m", g.null_spool_m}};
    if (d.rated_command_V > 0.0) {
      // % of the drop per % of the rated command.
      gain["gain_pct_per_pct"] = g.gain_Pa_per_V * d.rated_command_V / g.valve_drop_Pa;
      gain["overlap_pct"] = Percent(g.overlap_V, d.rated_command_V);
    }
    gain["curve"] = CurveToJson(g.curve, "load_pressure_Pa");
    doc["pressure_gain"] = gain;
  }
  if (d.threshold) {
    const ThresholdFigures& t = *d.threshold;
    doc["threshold"] = {{"threshold_V", t.threshold_V},
                        {"threshold_pct", d.rated_command_V > 0.0 ? Percent(t.threshold_V, d.rated_command_V) : 0.0},
                        {"resolution_V", t.resolution_V},
                        {"reversals", t.reversals},
                        {"source", t.source}};
  }
  if (d.leakage) {
    const LeakageFigures& l = *d.leakage;
    doc["leakage"] = {{"valve_drop_Pa", l.valve_drop_Pa},
                      {"null_leakage_m3_per_s", l.null_leakage_m3_per_s},
                      {"max_leakage_m3_per_s", l.max_leakage_m3_per_s},
                      {"max_leakage_command_V", l.max_leakage_command_V},
                      {"curve", CurveToJson(l.curve, "leakage_m3_per_s")}};
  }
  if (d.frequency) {
    doc["frequency_response"] = {{"bandwidth_3db_hz", d.frequency->bandwidth_3db_hz},
                                 {"phase_90_hz", d.frequency->phase_90_hz},
                                 {"source", d.frequency->source}};
  }
  doc["thesis"] = {{"primary_hysteresis_bound_pct", thesis_valve::kPrimaryHysteresisBound_pct},
                   {"notch_to_edge_low_m", thesis_valve::kNotchToEdgeLow_m},
                   {"notch_to_edge_high_m", thesis_valve::kNotchToEdgeHigh_m}};
  return doc;
}

std::string DatasheetTable(const Datasheet& d) {
  const double vr = d.rated_command_V;
  const auto pct = [vr](double volts) {
    return vr > 0.0 ? " (" + SixDigits(Percent(volts, vr)) + " % of rated)" : std::string();
  };
  std::vector<Row> rows;
  rows.push_back({"rated pressure drop", WithUnit(d.rated_drop_Pa / kMPa, "MPa"), ""});
  rows.push_back({"rated command", WithUnit(vr, "V"), ""});
  if (d.flow) {
    const FlowFigures& f = *d.flow;
    rows.push_back({"valve drop recorded (ps - pt)", WithUnit(f.valve_drop_Pa / kMPa, "MPa"), ""});
    rows.push_back({"rated flow (+)", WithUnit(f.rated_flow_m3_per_s / kLpm, "L/min"), ""});
    rows.push_back({"rated flow (-)", WithUnit(f.rated_flow_negative_m3_per_s / kLpm, "L/min"), ""});
    rows.push_back({"flow gain (+)", WithUnit(f.command_line_positive.slope / kLpm, "L/min/V"), ""});
    rows.push_back({"flow gain (-)", WithUnit(f.command_line_negative.slope / kLpm, "L/min/V"), ""});
    rows.push_back({"linearity", SixDigits(f.linearity_pct) + " % of rated flow", ""});
    rows.push_back({"symmetry", SixDigits(f.symmetry_pct) + " %", ""});
    rows.push_back({"hysteresis", WithUnit(f.hysteresis_V, "V") + pct(f.hysteresis_V), ""});
    if (f.pilot_hysteresis_V) {
      rows.push_back({"primary-stage hysteresis",
                      SixDigits(Percent(*f.pilot_hysteresis_V, valvemap::thesis::kPrimaryLinearRange_V)) + " % of " +
                          SixDigits(valvemap::thesis::kPrimaryLinearRange_V) + " V",
                      "< " + SixDigits(thesis_valve::kPrimaryHysteresisBound_pct) + " % (Sec. 2.2.1.5)"});
    }
    rows.push_back({"flow deadband (command)", WithUnit(f.deadband_command_V, "V") + pct(f.deadband_command_V), ""});
    rows.push_back({"flow edge (spool, per side)", WithUnit(f.flow_edge_spool_m / kMm, "mm"),
                    SixDigits(thesis_valve::kNotchToEdgeLow_m / kMm) + "-" +
                        SixDigits(thesis_valve::kNotchToEdgeHigh_m / kMm) + " mm notch-to-edge change (Sec. 3.2.3)"});
  }
  if (d.pressure_gain) {
    const PressureGainFigures& g = *d.pressure_gain;
    rows.push_back({"pressure gain (spool)", WithUnit(g.gain_Pa_per_m / kMPa / kMm, "MPa/mm"), ""});
    rows.push_back({"pressure gain (command)", WithUnit(g.gain_Pa_per_V / kMPa, "MPa/V"), ""});
    rows.push_back({"overlap (spool, per edge)", WithUnit(g.overlap_m / kMm, "mm"), ""});
    rows.push_back({"overlap (command)", WithUnit(g.overlap_V, "V") + pct(g.overlap_V), ""});
    rows.push_back({"hydraulic null (spool)", WithUnit(g.null_spool_m / kMm, "mm"), ""});
  }
  if (d.threshold) {
    const ThresholdFigures& t = *d.threshold;
    rows.push_back(
        {"threshold", WithUnit(t.threshold_V, "V") + pct(t.threshold_V) + " +- " + WithUnit(t.resolution_V, "V"), ""});
  }
  if (d.leakage) {
    const LeakageFigures& l = *d.leakage;
    rows.push_back({"internal leakage at null", WithUnit(l.null_leakage_m3_per_s / kLpm, "L/min"), ""});
    rows.push_back({"internal leakage, largest",
                    WithUnit(l.max_leakage_m3_per_s / kLpm, "L/min") + " at " + WithUnit(l.max_leakage_command_V, "V"),
                    ""});
  }
  if (d.frequency) {
    rows.push_back({"-3 dB frequency", WithUnit(d.frequency->bandwidth_3db_hz, "Hz"), ""});
    rows.push_back({"-90 deg frequency", WithUnit(d.frequency->phase_90_hz, "Hz"), ""});
  }
  std::size_t w0 = 6, w1 = 5;
  for (const Row& r : rows) {
    w0 = std::max(w0, r.figure.size());
    w1 = std::max(w1, r.value.size());
  }
  std::ostringstream out;
  out << "valve datasheet (ISO 10770-1 terms, docs/datasheet.md)\n";
  out << "  " << std::left << std::setw(static_cast<int>(w0)) << "figure"
      << "  " << std::setw(static_cast<int>(w1)) << "value"
      << "  thesis's valve\n";
  for (const Row& r : rows) {
    out << "  " << std::setw(static_cast<int>(w0)) << r.figure << "  " << std::setw(static_cast<int>(w1)) << r.value;
    if (!r.thesis.empty()) out << "  " << r.thesis;
    out << "\n";
  }
  std::string text = out.str();
  // No trailing blanks on rows without a thesis value.
  std::string trimmed;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) trimmed += line.erase(line.find_last_not_of(' ') + 1) + "\n";
  return trimmed;
}

}  // namespace valvemap::datasheet

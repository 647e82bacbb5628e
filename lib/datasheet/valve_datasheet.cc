#include "datasheet/valve_datasheet.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "base/json_document.h"
#include "datasheet/command_plateaus.h"

namespace valvemap::datasheet {
namespace {

// ISO 10770-1 figures over part of the range (docs/datasheet.md):
constexpr double kFlowBandLow = 0.1;       // hysteresis, gain and linearity over 10-90 % of rated flow:
constexpr double kFlowBandHigh = 0.9;      // off the deadband and the reversal at the rated command
constexpr int kFlowLevels = 81;            // flow levels the branches are compared at
constexpr double kPressureGainBand = 0.4;  // pressure gain within +-40 % of the valve drop
constexpr double kNullLeakageBand = 0.5;   // null leakage: steps with |p1 - p2| <= 50 % of the drop
// The primary stage's loop is measured on the middle half of the command range, away from the
// play that follows each reversal.
constexpr double kPilotCommandBand = 0.5;
// The spool has moved after a reversal once its step median leaves the reversal step's by this
// fraction of the record's spool range (0.5 %: 14 um on the flow test, 5x the LVDT noise).
constexpr double kThresholdDetectionFraction = 0.005;

// The held command steps of one valve test's record, once it has every column the test needs.
Expected<std::vector<CommandPlateau>> TestPlateaus(const Recording& r, const std::string& test,
                                                   std::initializer_list<Role> roles) {
  for (const Role role : roles) {
    if (!r.Has(role)) {
      return BadInput(r.source + ": the " + test + " record needs a column with role '" + std::string(ToString(role)) +
                      "'");
    }
  }
  return FindCommandPlateaus(r);
}

// value = a argument + b by least squares; Line{a, -b / a}.
Line FitLine(std::span<const double> argument, std::span<const double> value) {
  const double n = static_cast<double>(argument.size());
  const double mx = std::accumulate(argument.begin(), argument.end(), 0.0) / n;
  const double my = std::accumulate(value.begin(), value.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < argument.size(); ++i) {
    sxy += (argument[i] - mx) * (value[i] - my);
    sxx += (argument[i] - mx) * (argument[i] - mx);
  }
  const double slope = sxy / sxx;
  return {slope, mx - my / slope};
}

double Median(std::vector<double> values) {
  const std::size_t n = values.size();
  std::sort(values.begin(), values.end());
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<double> Difference(std::span<const double> a, std::span<const double> b) {
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

// The command on one branch at flow `level`, interpolated between the branch's steps sorted
// by flow; nullopt outside them.
std::optional<double> CommandAtFlow(std::vector<std::pair<double, double>> flow_command, double level) {
  std::sort(flow_command.begin(), flow_command.end());
  for (std::size_t i = 1; i < flow_command.size(); ++i) {
    const auto [q0, v0] = flow_command[i - 1];
    const auto [q1, v1] = flow_command[i];
    if (level >= q0 && level <= q1 && q1 > q0) return v0 + (v1 - v0) * (level - q0) / (q1 - q0);
  }
  return std::nullopt;
}

std::size_t FirstReversal(const std::vector<CommandPlateau>& plateaus) {
  for (std::size_t i = 2; i < plateaus.size(); ++i) {
    if (plateaus[i].direction != plateaus[i - 1].direction) return i;
  }
  return plateaus.size();
}

// The threshold (ISO 10770-1): at every reversal of the staircase, the command change from the
// reversal step to the first step where the spool has moved, less half a step (the midpoint
// between the last still step and the first moved one).
std::optional<ThresholdFigures> ReversalThreshold(const std::vector<CommandPlateau>& plateaus,
                                                  const std::vector<double>& spool, const std::string& source) {
  const auto [lo, hi] = std::minmax_element(spool.begin(), spool.end());
  const double detection = kThresholdDetectionFraction * (*hi - *lo);
  double sum = 0.0, step = 0.0;
  int reversals = 0;
  for (std::size_t r = 1; r + 1 < plateaus.size(); ++r) {
    const int turn = plateaus[r + 1].direction;
    if (plateaus[r].direction == 0 || turn == plateaus[r].direction) continue;
    for (std::size_t j = r + 1; j < plateaus.size() && plateaus[j].direction == turn; ++j) {
      if (std::abs(spool[j] - spool[r]) > detection) {
        sum += 0.5 * (std::abs(plateaus[j - 1].command_V - plateaus[r].command_V) +
                      std::abs(plateaus[j].command_V - plateaus[r].command_V));
        step = std::max(step, std::abs(plateaus[r + 1].command_V - plateaus[r].command_V));
        ++reversals;
        break;
      }
    }
  }
  if (reversals == 0) return std::nullopt;
  return ThresholdFigures{sum / reversals, 0.5 * step, reversals, source};
}

std::vector<CurvePoint> Curve(const std::vector<CommandPlateau>& plateaus, const std::vector<double>& spool,
                              const std::vector<double>& value) {
  std::vector<CurvePoint> curve;
  for (std::size_t i = 0; i < plateaus.size(); ++i) {
    curve.push_back({plateaus[i].command_V, spool.empty() ? 0.0 : spool[i], value[i], plateaus[i].direction});
  }
  return curve;
}

// The primary stage's loop width in command: two parallel lines through the rising and the
// falling steps' dp_pilot (after the first reversal, within the middle of the command range);
// their horizontal distance.
std::optional<double> PilotHysteresis(const Recording& r, const std::vector<CommandPlateau>& plateaus,
                                      double rated_command_V) {
  const auto column =
      std::find_if(r.columns.begin(), r.columns.end(), [](const Column& c) { return c.name == "dp_pilot"; });
  if (column == r.columns.end()) return std::nullopt;
  // The primary stage settles within its 5 ms lag (eq 2.19), far under a sample: the mean of
  // each step after its first sample (the pressure channels have no spikes).
  std::vector<double> pilot;
  for (const CommandPlateau& p : plateaus) {
    pilot.push_back(std::accumulate(column->values.begin() + static_cast<std::ptrdiff_t>(p.begin + 1),
                                    column->values.begin() + static_cast<std::ptrdiff_t>(p.end), 0.0) /
                    static_cast<double>(p.end - p.begin - 1));
  }
  std::vector<double> v[2], p[2];
  for (std::size_t i = FirstReversal(plateaus); i < plateaus.size(); ++i) {
    if (std::abs(plateaus[i].command_V) > kPilotCommandBand * rated_command_V) continue;
    const int b = plateaus[i].direction > 0 ? 0 : 1;
    v[b].push_back(plateaus[i].command_V);
    p[b].push_back(pilot[i]);
  }
  if (v[0].size() < 2 || v[1].size() < 2) return std::nullopt;
  double sxy = 0.0, sxx = 0.0, mean_v[2], mean_p[2];
  for (int b = 0; b < 2; ++b) {
    mean_v[b] = std::accumulate(v[b].begin(), v[b].end(), 0.0) / static_cast<double>(v[b].size());
    mean_p[b] = std::accumulate(p[b].begin(), p[b].end(), 0.0) / static_cast<double>(p[b].size());
    for (std::size_t i = 0; i < v[b].size(); ++i) {
      sxy += (v[b][i] - mean_v[b]) * (p[b][i] - mean_p[b]);
      sxx += (v[b][i] - mean_v[b]) * (v[b][i] - mean_v[b]);
    }
  }
  const double slope = sxy / sxx;
  if (!(std::abs(slope) > 0.0)) return std::nullopt;
  // Offsets b = mean_p - slope mean_v; width in command |b_rising - b_falling| / slope.
  return std::abs((mean_p[0] - slope * mean_v[0]) - (mean_p[1] - slope * mean_v[1])) / std::abs(slope);
}

Expected<FlowFigures> FlowFromRecord(const Recording& r, const DatasheetOptions& options, double& rated_command_V) {
  Expected<std::vector<CommandPlateau>> found =
      TestPlateaus(r, "flow-triangle", {Role::kVoltage, Role::kSpool, Role::kFlow, Role::kSupply, Role::kTank});
  if (!found) return std::unexpected(found.error());
  const std::vector<CommandPlateau>& plateaus = *found;
  const std::vector<double> spool = SettledMedians(r.Values(Role::kSpool), plateaus);
  const std::vector<double> flow = SettledMedians(r.Values(Role::kFlow), plateaus);
  const std::vector<double> drop = SettledMedians(Difference(r.Values(Role::kSupply), r.Values(Role::kTank)), plateaus);
  FlowFigures f;
  f.valve_drop_Pa = Median(drop);
  if (!(f.valve_drop_Pa > 0.0)) return BadInput(r.source + ": expected ps - pt > 0 in the flow-triangle record");
  std::vector<double> rated(plateaus.size());
  for (std::size_t i = 0; i < plateaus.size(); ++i) {
    // Two turbulent edges in series: flow scales with the root of the drop (eq 3.2).
    rated[i] = flow[i] * std::sqrt(options.rated_drop_Pa / std::max(drop[i], 1.0));
  }
  if (!options.rated_command_V) {
    rated_command_V = 0.0;
    for (const CommandPlateau& p : plateaus) rated_command_V = std::max(rated_command_V, std::abs(p.command_V));
  }
  f.curve = Curve(plateaus, spool, rated);

  const auto flow_at = [&](double command_V) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < plateaus.size(); ++i) {
      if (std::abs(plateaus[i].command_V - command_V) < std::abs(plateaus[best].command_V - command_V)) best = i;
    }
    return rated[best];
  };
  f.rated_flow_m3_per_s = flow_at(rated_command_V);
  f.rated_flow_negative_m3_per_s = -flow_at(-rated_command_V);
  if (!(f.rated_flow_m3_per_s > 0.0 && f.rated_flow_negative_m3_per_s > 0.0)) {
    return BadInput(r.source + ": expected flow of both polarities, positive at +" + std::to_string(rated_command_V) +
                    " V and negative at -" + std::to_string(rated_command_V) + " V");
  }

  double linearity = 0.0;
  for (const int s : {1, -1}) {
    const double rated_s = s > 0 ? f.rated_flow_m3_per_s : f.rated_flow_negative_m3_per_s;
    std::vector<std::pair<double, double>> rising, falling;
    std::vector<double> spool_s, flow_s;
    for (std::size_t i = 0; i < plateaus.size(); ++i) {
      const double q = s * rated[i];
      if (q <= 0.0 || s * plateaus[i].command_V <= 0.0) continue;
      if (plateaus[i].direction > 0) rising.push_back({q, plateaus[i].command_V});
      if (plateaus[i].direction < 0) falling.push_back({q, plateaus[i].command_V});
      if (q >= kFlowBandLow * rated_s && q <= kFlowBandHigh * rated_s) {
        spool_s.push_back(spool[i]);
        flow_s.push_back(rated[i]);
      }
    }
    std::vector<double> levels, mean_command;
    for (int k = 0; k < kFlowLevels; ++k) {
      const double level = rated_s * (kFlowBandLow + (kFlowBandHigh - kFlowBandLow) * k / (kFlowLevels - 1));
      const std::optional<double> up = CommandAtFlow(rising, level), down = CommandAtFlow(falling, level);
      if (!up || !down) {
        return BadInput(r.source + ": expected rising and falling steps over 10-90 % of the rated flow on the " +
                        (s > 0 ? "positive" : "negative") + " side");
      }
      f.hysteresis_V = std::max(f.hysteresis_V, std::abs(*down - *up));
      levels.push_back(s * level);
      mean_command.push_back(0.5 * (*up + *down));
    }
    const Line command_line = FitLine(mean_command, levels);
    for (std::size_t k = 0; k < levels.size(); ++k) {
      linearity = std::max(
          linearity, std::abs(levels[k] - command_line.slope * (mean_command[k] - command_line.intercept)) / rated_s);
    }
    if (spool_s.size() < 2)
      return BadInput(r.source + ": expected at least two steps within 10-90 % of the rated flow");
    const Line spool_line = FitLine(spool_s, flow_s);
    (s > 0 ? f.command_line_positive : f.command_line_negative) = command_line;
    (s > 0 ? f.spool_line_positive : f.spool_line_negative) = spool_line;
  }
  f.linearity_pct = 100.0 * linearity;
  const double k_pos = f.command_line_positive.slope, k_neg = f.command_line_negative.slope;
  f.symmetry_pct = 100.0 * std::abs(k_pos - k_neg) / std::max(k_pos, k_neg);
  f.deadband_command_V = f.command_line_positive.intercept - f.command_line_negative.intercept;
  f.flow_edge_spool_m = 0.5 * (f.spool_line_positive.intercept - f.spool_line_negative.intercept);
  f.pilot_hysteresis_V = PilotHysteresis(r, plateaus, rated_command_V);
  return f;
}

Expected<PressureGainFigures> PressureGainFromRecord(const Recording& r, std::optional<ThresholdFigures>& threshold) {
  Expected<std::vector<CommandPlateau>> found =
      TestPlateaus(r, "pressure-gain",
                   {Role::kVoltage, Role::kSpool, Role::kPressureA, Role::kPressureB, Role::kSupply, Role::kTank});
  if (!found) return std::unexpected(found.error());
  const std::vector<CommandPlateau>& plateaus = *found;
  const std::vector<double> load = Difference(r.Values(Role::kPressureA), r.Values(Role::kPressureB));
  const std::span<const double> x = r.Values(Role::kSpool);
  PressureGainFigures g;
  g.valve_drop_Pa = Median(Difference(r.Values(Role::kSupply), r.Values(Role::kTank)));
  const double band = kPressureGainBand * g.valve_drop_Pa;
  // Against the spool: every sample (the load pressure follows the spool without lag: the
  // blocked ports hold no volume that matters at these rates).
  std::vector<double> near_x, near_load;
  for (std::size_t i = 0; i < load.size(); ++i) {
    if (std::abs(load[i]) <= band) {
      near_x.push_back(x[i]);
      near_load.push_back(load[i]);
    }
  }
  if (near_x.size() < 3) {
    return BadInput(r.source + ": expected the load pressure p1 - p2 to cross null within +-40 % of ps - pt");
  }
  const Line spool_line = FitLine(near_x, near_load);
  g.gain_Pa_per_m = spool_line.slope;
  g.null_spool_m = spool_line.intercept;
  // Against the command: the settled steps of each branch within the band.
  const std::vector<double> spool = SettledMedians(x, plateaus);
  const std::vector<double> load_steps = SettledMedians(load, plateaus);
  double gain_sum = 0.0;
  int branches = 0;
  // After the first reversal only: the first leg starts from rest, stuck at null until the
  // command has crossed the play and the break-away force.
  for (const int direction : {1, -1}) {
    std::vector<double> v, p;
    for (std::size_t i = FirstReversal(plateaus); i < plateaus.size(); ++i) {
      if (plateaus[i].direction == direction && std::abs(load_steps[i]) <= band) {
        v.push_back(plateaus[i].command_V);
        p.push_back(load_steps[i]);
      }
    }
    if (v.size() >= 2) {
      gain_sum += FitLine(v, p).slope;
      ++branches;
    }
  }
  if (branches == 0) {
    return BadInput(r.source + ": expected at least two held steps within +-40 % of ps - pt on a branch");
  }
  g.gain_Pa_per_V = gain_sum / branches;
  // The covered edges' laminar leakage splits the drop in proportion to their lengths, so the
  // load pressure runs linearly from -drop to +drop across the overlap (spool_flow_law.h).
  g.overlap_m = g.valve_drop_Pa / g.gain_Pa_per_m;
  g.overlap_V = g.valve_drop_Pa / g.gain_Pa_per_V;
  g.curve = Curve(plateaus, spool, load_steps);
  threshold = ReversalThreshold(plateaus, spool, r.source);
  return g;
}

Expected<LeakageFigures> LeakageFromRecord(const Recording& r, const DatasheetOptions& options) {
  Expected<std::vector<CommandPlateau>> found =
      TestPlateaus(r, "internal-leakage",
                   {Role::kVoltage, Role::kFlow, Role::kPressureA, Role::kPressureB, Role::kSupply, Role::kTank});
  if (!found) return std::unexpected(found.error());
  const std::vector<CommandPlateau>& plateaus = *found;
  const std::vector<double> flow = SettledMedians(r.Values(Role::kFlow), plateaus);
  const std::vector<double> load =
      SettledMedians(Difference(r.Values(Role::kPressureA), r.Values(Role::kPressureB)), plateaus);
  const std::vector<double> spool =
      r.Has(Role::kSpool) ? SettledMedians(r.Values(Role::kSpool), plateaus) : std::vector<double>{};
  LeakageFigures l;
  l.valve_drop_Pa = Median(SettledMedians(Difference(r.Values(Role::kSupply), r.Values(Role::kTank)), plateaus));
  if (!(l.valve_drop_Pa > 0.0)) return BadInput(r.source + ": expected ps - pt > 0 in the internal-leakage record");
  // Laminar clearance flow scales with the drop (eq 3.3).
  const double scale = options.rated_drop_Pa / l.valve_drop_Pa;
  std::vector<double> rated(flow.size());
  double null_sum = 0.0;
  int null_steps = 0;
  for (std::size_t i = 0; i < flow.size(); ++i) {
    rated[i] = flow[i] * scale;
    if (rated[i] > l.max_leakage_m3_per_s) {
      l.max_leakage_m3_per_s = rated[i];
      l.max_leakage_command_V = plateaus[i].command_V;
    }
    if (std::abs(load[i]) <= kNullLeakageBand * l.valve_drop_Pa) {
      null_sum += rated[i];
      ++null_steps;
    }
  }
  if (null_steps == 0) {
    return BadInput(r.source + ": expected held steps with |p1 - p2| within 50 % of ps - pt (the null)");
  }
  l.null_leakage_m3_per_s = null_sum / null_steps;
  l.curve = Curve(plateaus, spool, rated);
  return l;
}

}  // namespace

Expected<void> AssignRecord(const Recording& recording, DatasheetRecords& records) {
  const MetadataEntry* procedure = recording.FindMetadata("procedure");
  const std::string name = procedure ? procedure->text : "";
  const Recording** slot = name == "flow-triangle"      ? &records.flow
                           : name == "pressure-gain"    ? &records.pressure_gain
                           : name == "internal-leakage" ? &records.leakage
                                                        : nullptr;
  if (slot == nullptr) {
    return BadInput(recording.source +
                    ": expected a '# procedure: flow-triangle', 'pressure-gain' or "
                    "'internal-leakage' line naming the valve test" +
                    (procedure ? ", got '" + name + "'" : ""));
  }
  if (*slot != nullptr) {
    return BadInput(recording.source + ": a second " + name + " record (the first: " + (*slot)->source + ")");
  }
  *slot = &recording;
  return {};
}

Expected<void> DatasheetOptions::Validate() const {
  if (!(rated_drop_Pa > 0.0)) return UsageError("the rated pressure drop must be positive");
  if (rated_command_V && !(*rated_command_V > 0.0)) return UsageError("the rated command must be positive");
  return {};
}

Expected<Datasheet> ComputeDatasheet(const DatasheetRecords& records, const DatasheetOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (records.flow == nullptr && !options.rated_command_V) {
    return UsageError("give a flow-triangle record or the rated command");
  }
  Datasheet d;
  d.rated_drop_Pa = options.rated_drop_Pa;
  d.rated_command_V = options.rated_command_V.value_or(0.0);
  if (records.flow) {
    Expected<FlowFigures> flow = FlowFromRecord(*records.flow, options, d.rated_command_V);
    if (!flow) return std::unexpected(flow.error());
    d.flow = *flow;
  }
  if (records.pressure_gain) {
    Expected<PressureGainFigures> gain = PressureGainFromRecord(*records.pressure_gain, d.threshold);
    if (!gain) return std::unexpected(gain.error());
    d.pressure_gain = *gain;
  }
  // The threshold from the finest staircase: the pressure-gain test's when it has one.
  if (!d.threshold && records.flow) {
    Expected<std::vector<CommandPlateau>> plateaus = FindCommandPlateaus(*records.flow);
    if (!plateaus) return std::unexpected(plateaus.error());
    d.threshold = ReversalThreshold(*plateaus, SettledMedians(records.flow->Values(Role::kSpool), *plateaus),
                                    records.flow->source);
  }
  if (records.leakage) {
    Expected<LeakageFigures> leakage = LeakageFromRecord(*records.leakage, options);
    if (!leakage) return std::unexpected(leakage.error());
    d.leakage = *leakage;
  }
  return d;
}

Expected<FrequencyFigures> ReadFrequencyFigures(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "frf", 1);
  if (!document) return std::unexpected(document.error());
  FrequencyFigures f;
  f.source = path;
  for (const auto& [key, value] :
       {std::pair{"bandwidth_3db_hz", &f.bandwidth_3db_hz}, std::pair{"phase_90_hz", &f.phase_90_hz}}) {
    const auto field = document->find(key);
    if (field == document->end() || !field->is_number() || !(field->get<double>() > 0.0) ||
        !std::isfinite(field->get<double>())) {
      return BadInput(path + ": expected a positive number in \"" + key + "\"");
    }
    *value = field->get<double>();
  }
  return f;
}

}  // namespace valvemap::datasheet

// The valve datasheet (ISO 10770-1 static figures, docs/datasheet.md) from quasi-static test
// records: flow versus command (ports A and B joined through the meter, the valve drop held),
// pressure gain (ports blocked, through null) and internal leakage (ports blocked, the tank
// return). SI throughout: V, m, Pa, m^3/s; percentages where the standard states them so.
//
// Every figure comes from the steps' settled medians (command_plateaus.h). A branch is the
// steps the command rose into (rising) or fell into (falling).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap::datasheet {

// One point of a curve: a step's settled medians.
struct CurvePoint {
  double command_V = 0.0;
  double spool_m = 0.0;
  double value = 0.0;  // flow [m^3/s] or load pressure [Pa], as the curve says
  int direction = 0;   // the step's branch: +1 rising, -1 falling, 0 the first step
};

// A straight line value = slope (argument - intercept), fitted by least squares.
struct Line {
  double slope = 0.0;
  double intercept = 0.0;  // where it crosses value 0, in the argument's unit
};

struct FlowFigures {
  double valve_drop_Pa = 0.0;                         // median ps - pt of the record
  double rated_flow_m3_per_s = 0.0;                   // at +rated command, at the rated drop
  double rated_flow_negative_m3_per_s = 0.0;          // at -rated command (magnitude)
  Line command_line_positive, command_line_negative;  // flow [m^3/s] vs mean command [V]
  Line spool_line_positive, spool_line_negative;      // flow [m^3/s] vs spool [m]
  double linearity_pct = 0.0;                         // max deviation from the lines, % of rated flow
  double symmetry_pct = 0.0;                          // (larger - smaller flow gain) / larger, %
  double hysteresis_V = 0.0;                          // largest rising/falling command difference at equal flow
  double deadband_command_V = 0.0;                    // between the two lines' zero-flow commands
  double flow_edge_spool_m = 0.0;                     // mean of the spool lines' zero-flow positions (per edge)
  std::optional<double> pilot_hysteresis_V;           // primary stage, from dp_pilot when recorded
  std::vector<CurvePoint> curve;                      // flow at the rated drop
};

struct PressureGainFigures {
  double valve_drop_Pa = 0.0;
  double gain_Pa_per_m = 0.0;     // d(p1 - p2)/dx within +-40 % of the drop
  double gain_Pa_per_V = 0.0;     // d(p1 - p2)/dV, mean of the branches crossing null after the first reversal
  double overlap_m = 0.0;         // drop / gain_Pa_per_m (per edge)
  double overlap_V = 0.0;         // drop / gain_Pa_per_V
  double null_spool_m = 0.0;      // where p1 - p2 = 0
  std::vector<CurvePoint> curve;  // load pressure p1 - p2
};

struct LeakageFigures {
  double valve_drop_Pa = 0.0;
  double null_leakage_m3_per_s = 0.0;  // mean over the steps with |p1 - p2| <= 50 % of the drop, at the rated drop
  double max_leakage_m3_per_s = 0.0;
  double max_leakage_command_V = 0.0;
  std::vector<CurvePoint> curve;  // tank return at the rated drop
};

struct ThresholdFigures {
  double threshold_V = 0.0;   // the reversals' mean command change before the spool moves
  double resolution_V = 0.0;  // half the record's command step
  int reversals = 0;
  std::string source;  // the record it was measured on
};

// The -3 dB and -90 deg frequencies of a "valvemap/frf/1" document (sysid frf).
struct FrequencyFigures {
  double bandwidth_3db_hz = 0.0;
  double phase_90_hz = 0.0;
  std::string source;
};

struct DatasheetOptions {
  double rated_drop_Pa = 7e6;             // the flow and leakage are stated at this drop
  std::optional<double> rated_command_V;  // default: the flow record's largest |command|
  // kUsage error naming the bad field.
  Expected<void> Validate() const;
};

struct Datasheet {
  double rated_drop_Pa = 0.0;
  double rated_command_V = 0.0;
  std::optional<FlowFigures> flow;
  std::optional<PressureGainFigures> pressure_gain;
  std::optional<LeakageFigures> leakage;
  std::optional<ThresholdFigures> threshold;
  std::optional<FrequencyFigures> frequency;
};

// The records by test, each optional (a missing test leaves its figures out).
struct DatasheetRecords {
  const Recording* flow = nullptr;           // valvesim flow-triangle
  const Recording* pressure_gain = nullptr;  // valvesim pressure-gain
  const Recording* leakage = nullptr;        // valvesim internal-leakage
};

// Which test a record is, from its "# procedure:" metadata line. kBadInput error naming the
// file when the line is absent or names another procedure.
Expected<void> AssignRecord(const Recording& recording, DatasheetRecords& records);

// The datasheet. Needs the flow record, or a rated command in `options`. kBadInput errors name
// the record and what it lacks (a role, a staircase, flow on both polarities, a null crossing).
Expected<Datasheet> ComputeDatasheet(const DatasheetRecords& records, const DatasheetOptions& options);

// Reads bandwidth_3db_hz and phase_90_hz from a "valvemap/frf/1" document at `path`.
// kBadInput error with file:line:column on a syntax error, naming a missing or non-positive field.
Expected<FrequencyFigures> ReadFrequencyFigures(const std::string& path);

}  // namespace valvemap::datasheet

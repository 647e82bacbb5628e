// A recording reduced to what a stage fit needs: one input and one output column, uniformly
// sampled, with the supply pressure and oil temperature it was taken at.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap {

struct StageRecord {
  std::string name;                  // source file
  double ts_s = 0.0;                 // sample period [s]
  bool ts_from_time_column = false;  // false: RecordColumns::default_ts_s was used
  std::vector<double> input;         // SI (V, Pa)
  std::vector<double> output;        // SI (Pa, m)
  std::string input_unit;            // the SI unit of the columns' quantities ("V", "Pa", "1")
  std::string output_unit;
  std::optional<double> supply_Pa;
  std::optional<double> temperature_degC;
  bool output_from_fallback = false;  // RecordColumns::output was absent; output_fallback used
};

// Which columns to use: a column name as written in the header (without its unit,
// case-insensitive) or a role name (v, dp, x, ...; log/column_role.h). `default_ts_s`, when
// given, is the sample period used for a recording without a time column.
struct RecordColumns {
  std::string input;
  std::string output;
  std::optional<double> default_ts_s;
  // Taken where `output` is absent (same matching), e.g. "dp = p1 - p2" (log/csv_reader.h) for
  // a ports-blocked primary-stage test whose pilot chambers were logged as p1 and p2.
  std::optional<std::string> output_fallback = std::nullopt;
};

// Extracts the record. Supply pressure: the mean of the 'ps' column, else the metadata
// "supply_pressure" or "ps"; temperature: the mean of the 'temp' column, else the metadata
// "temperature" or "oil_temperature". kBadInput errors:
//   "<file>: missing input column \"v\" (columns: t, v, x)"
//   "<file>: no time column and no --ts given (the sample period is needed)"
//   "<file>: expected uniform sampling ..." (signal/delay_estimate.h)
Expected<StageRecord> ToStageRecord(const Recording& recording, const RecordColumns& columns);

}  // namespace valvemap

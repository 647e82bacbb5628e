// What ingestion made of a recording, in numbers: the figures `valvemap info` prints so a user
// can check a file before fitting it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "log/recording.h"

namespace valvemap {

// Range and mean of one column, in its internal unit (SiUnitName of its quantity).
struct ColumnSummary {
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
};

struct RecordingSummary {
  std::size_t rows = 0;
  std::size_t dropped_rows = 0;
  std::optional<double> duration_s;      // last minus first time [s]; with a time column only
  std::optional<double> sample_rate_hz;  // (rows - 1) / duration [Hz]; with 2 rows or more
  std::vector<ColumnSummary> columns;    // one per Recording::columns, same order
};

// Summarises `recording` (which has at least one row, as ParseRecording guarantees).
RecordingSummary Summarize(const Recording& recording);

}  // namespace valvemap

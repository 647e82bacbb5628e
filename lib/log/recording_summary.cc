#include "log/recording_summary.h"

#include <algorithm>
#include <numeric>

namespace valvemap {

RecordingSummary Summarize(const Recording& recording) {
  VALVEMAP_CHECK(recording.rows > 0);
  RecordingSummary summary;
  summary.rows = recording.rows;
  summary.dropped_rows = recording.dropped_rows;
  for (const Column& column : recording.columns) {
    VALVEMAP_CHECK(column.values.size() == recording.rows);
    const auto [min, max] = std::minmax_element(column.values.begin(), column.values.end());
    const double sum = std::accumulate(column.values.begin(), column.values.end(), 0.0);
    summary.columns.push_back({*min, *max, sum / static_cast<double>(recording.rows)});
  }
  if (const std::span<const double> t = recording.Values(Role::kTime); !t.empty()) {
    summary.duration_s = t.back() - t.front();
    if (t.size() >= 2) summary.sample_rate_hz = static_cast<double>(t.size() - 1) / *summary.duration_s;
  }
  return summary;
}

}  // namespace valvemap

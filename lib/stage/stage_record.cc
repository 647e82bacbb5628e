#include "stage/stage_record.h"

#include <algorithm>
#include <cctype>
#include <numeric>

#include "signal/delay_estimate.h"

namespace valvemap {
namespace {

bool SameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

const Column* FindColumn(const Recording& recording, const std::string& choice) {
  for (const Column& column : recording.columns) {
    if (SameName(column.name, choice) || column.header == choice) return &column;
  }
  if (const std::optional<Role> role = RoleFromString(choice)) return recording.Find(*role);
  return nullptr;
}

std::optional<double> ColumnMeanOrMetadata(const Recording& recording, Role role,
                                           std::initializer_list<std::string_view> keys) {
  const std::span<const double> values = recording.Values(role);
  if (!values.empty()) return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  for (std::string_view key : keys) {
    if (std::optional<double> value = recording.MetadataValue(key)) return value;
  }
  return std::nullopt;
}

}  // namespace

Expected<StageRecord> ToStageRecord(const Recording& recording, const RecordColumns& columns) {
  std::string names;
  for (const Column& column : recording.columns) names += (names.empty() ? "" : ", ") + column.name;
  const Column* input = FindColumn(recording, columns.input);
  if (input == nullptr)
    return BadInput(recording.source + ": missing input column \"" + columns.input + "\" (columns: " + names + ")");
  const Column* output = FindColumn(recording, columns.output);
  const bool fallback = output == nullptr && columns.output_fallback;
  if (fallback) output = FindColumn(recording, *columns.output_fallback);
  if (output == nullptr)
    return BadInput(recording.source + ": missing output column \"" + columns.output + "\" (columns: " + names + ")");

  StageRecord record;
  record.name = recording.source;
  record.input = input->values;
  record.output = output->values;
  record.output_from_fallback = fallback;
  record.input_unit = SiUnitName(input->unit.quantity);
  record.output_unit = SiUnitName(output->unit.quantity);
  const std::span<const double> t = recording.Values(Role::kTime);
  if (!t.empty()) {
    Expected<double> ts = UniformSamplePeriod(t, recording.source);
    if (!ts) return std::unexpected(ts.error());
    record.ts_s = *ts;
    record.ts_from_time_column = true;
  } else if (columns.default_ts_s) {
    record.ts_s = *columns.default_ts_s;
  } else {
    return BadInput(recording.source + ": no time column and no --ts given (the sample period is needed)");
  }
  record.supply_Pa = ColumnMeanOrMetadata(recording, Role::kSupply, {"supply_pressure", "ps"});
  record.temperature_degC = ColumnMeanOrMetadata(recording, Role::kTemperature, {"temperature", "oil_temperature"});
  return record;
}

}  // namespace valvemap

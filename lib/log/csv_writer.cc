#include "log/csv_writer.h"

#include <charconv>

#include "base/atomic_file.h"
#include "log/units.h"

namespace valvemap {

std::string FormatRecording(const std::vector<std::pair<std::string, std::string>>& metadata,
                            const std::vector<OutputColumn>& columns) {
  std::string text;
  for (const auto& [key, value] : metadata) text += "# " + key + ": " + value + "\n";

  std::vector<Unit> units;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const OutputColumn& column = columns[c];
    VALVEMAP_CHECK(column.values.size() == columns.front().values.size());
    VALVEMAP_CHECK(column.significant_digits >= 1 && column.significant_digits <= 17);
    if (column.unit.empty()) {
      units.push_back(Unit{});
    } else {
      Expected<Unit> unit = ParseUnit(column.unit);
      VALVEMAP_CHECK(unit.has_value());
      units.push_back(*unit);
    }
    if (c > 0) text += ',';
    text += column.name;
    if (!column.unit.empty()) text += " [" + column.unit + "]";
  }
  text += '\n';

  const std::size_t rows = columns.empty() ? 0 : columns.front().values.size();
  // std::to_chars in general format with a precision is printf's %.*g, without the locale.
  char buffer[64];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) text += ',';
      const double value = units[c].FromSi(columns[c].values[r]);
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general,
                                        columns[c].significant_digits);
      text.append(buffer, result.ptr);
    }
    text += '\n';
  }
  return text;
}

Expected<void> WriteRecording(const std::string& path, const std::vector<std::pair<std::string, std::string>>& metadata,
                              const std::vector<OutputColumn>& columns) {
  return WriteFileAtomically(path, FormatRecording(metadata, columns));
}

}  // namespace valvemap

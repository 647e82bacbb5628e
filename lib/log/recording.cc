#include "log/recording.h"

#include <algorithm>

#include "base/error.h"

namespace valvemap {

const Column* Recording::Find(Role role) const {
  const auto found =
      std::find_if(columns.begin(), columns.end(), [role](const Column& column) { return column.role == role; });
  return found == columns.end() ? nullptr : &*found;
}

std::span<const double> Recording::Values(Role role) const {
  const Column* column = Find(role);
  return column == nullptr ? std::span<const double>() : std::span<const double>(column->values);
}

SourcePosition Recording::Locate(std::size_t row, const Column& column) const {
  VALVEMAP_CHECK(row < rows);
  if (line_runs.empty() || cell_steps.size() != rows * fields) return {};  // none, or stale
  const auto run =
      std::prev(std::upper_bound(line_runs.begin(), line_runs.end(), row,
                                 [](std::size_t r, const LineRun& candidate) { return r < candidate.row; }));
  SourcePosition position;
  position.line = run->line + static_cast<long>(row - run->row);
  const std::size_t first = row * fields;
  for (std::size_t cell = first; cell <= first + column.field; ++cell) {
    if (cell_steps[cell] != kLongStep) {
      position.column += cell_steps[cell];
      continue;
    }
    const auto long_step =
        std::lower_bound(long_steps.begin(), long_steps.end(), cell,
                         [](const std::pair<std::size_t, long>& entry, std::size_t c) { return entry.first < c; });
    VALVEMAP_CHECK(long_step != long_steps.end() && long_step->first == cell);
    position.column += long_step->second;
  }
  return position;
}

std::string Recording::CellLocation(std::size_t row, Role role) const {
  const Column* column = Find(role);
  VALVEMAP_CHECK(column != nullptr);
  const SourcePosition position = Locate(row, *column);
  if (position.line == 0) return source + ": data row " + std::to_string(row + 1);
  return source + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

const MetadataEntry* Recording::FindMetadata(std::string_view key) const {
  const auto found =
      std::find_if(metadata.begin(), metadata.end(), [key](const MetadataEntry& entry) { return entry.key == key; });
  return found == metadata.end() ? nullptr : &*found;
}

std::optional<double> Recording::MetadataValue(std::string_view key) const {
  const MetadataEntry* entry = FindMetadata(key);
  return entry == nullptr ? std::nullopt : entry->value;
}

}  // namespace valvemap

#include "log/recording.h"

#include <algorithm>

namespace valvemap {

const Column* Recording::Find(Role role) const {
  const auto found = std::find_if(columns.begin(), columns.end(),
                                  [role](const Column& column) { return column.role == role; });
  return found == columns.end() ? nullptr : &*found;
}

std::span<const double> Recording::Values(Role role) const {
  const Column* column = Find(role);
  return column == nullptr ? std::span<const double>() : std::span<const double>(column->values);
}

const MetadataEntry* Recording::FindMetadata(std::string_view key) const {
  const auto found = std::find_if(metadata.begin(), metadata.end(),
                                  [key](const MetadataEntry& entry) { return entry.key == key; });
  return found == metadata.end() ? nullptr : &*found;
}

std::optional<double> Recording::MetadataValue(std::string_view key) const {
  const MetadataEntry* entry = FindMetadata(key);
  return entry == nullptr ? std::nullopt : entry->value;
}

}  // namespace valvemap

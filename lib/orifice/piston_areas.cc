#include "orifice/piston_areas.h"

#include <cmath>

#include "base/number_text.h"

namespace valvemap {
namespace {

bool IsArea(double value_m2) { return std::isfinite(value_m2) && value_m2 > 0.0; }

// The area [m^2] in the metadata entry `si_key` (a number in m^2, or with an area unit) or
// `unit_key` (a number with an area unit), nothing when neither is there.
Expected<std::optional<double>> MetadataArea(const Recording& recording, std::string_view si_key,
                                             std::string_view unit_key) {
  for (const std::string_view key : {si_key, unit_key}) {
    const MetadataEntry* entry = recording.FindMetadata(key);
    if (entry == nullptr) continue;
    const bool unit_ok = entry->unit ? entry->unit->quantity == Quantity::kArea : key == si_key;
    if (!entry->value || !unit_ok || !IsArea(*entry->value)) {
      return BadInput(recording.source + ": metadata '" + entry->raw_key +
                      "': expected an area > 0 with an area unit (m^2, cm^2, mm^2, in^2), got '" + entry->text + "'");
    }
    return std::optional<double>(*entry->value);
  }
  return std::optional<double>();
}

}  // namespace

Expected<void> PistonAreaOptions::Validate() const {
  for (const auto& [flag, area] :
       {std::pair{"--piston-area-m2", piston_area_m2}, std::pair{"--rod-area-m2", rod_area_m2}}) {
    if (area && !IsArea(*area)) {
      return UsageError(std::string(flag) + ": expected an area > 0 m^2, got " + SixDigits(*area));
    }
  }
  return {};
}

Expected<PistonAreas> ResolvePistonAreas(const Recording& recording, const PistonAreaOptions& options) {
  PistonAreas areas;
  if (options.piston_area_m2) {
    areas.blank_m2 = *options.piston_area_m2;
    areas.blank_from = "--piston-area-m2";
  } else {
    Expected<std::optional<double>> blank = MetadataArea(recording, "piston_area_m2", "piston_area");
    if (!blank) return std::unexpected(blank.error());
    if (!*blank) {
      return BadInput(recording.source +
                      ": no piston area for the flow from displacement: give --piston-area-m2 A "
                      "or the metadata line '# piston_area_m2: A' (or '# piston area: A UNIT', "
                      "any area unit)");
    }
    areas.blank_m2 = **blank;
    areas.blank_from = "metadata";
  }
  if (options.rod_area_m2) {
    areas.rod_m2 = *options.rod_area_m2;
    areas.rod_from = "--rod-area-m2";
  } else {
    Expected<std::optional<double>> rod = MetadataArea(recording, "rod_area_m2", "rod_area");
    if (!rod) return std::unexpected(rod.error());
    if (*rod) {
      areas.rod_m2 = **rod;
      areas.rod_from = "metadata";
    }
  }
  return areas;
}

}  // namespace valvemap

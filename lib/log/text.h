// Small text helpers shared by the log readers: trimming and the name normalisation used for
// metadata keys and column-role aliases.
#pragma once

#include <string>
#include <string_view>

namespace valvemap {

// `text` without leading and trailing spaces and tabs.
std::string_view TrimSpaces(std::string_view text);

// Lower case (ASCII), with runs of ' ', '-' and '_' folded to one '_' and none at either end:
// "Supply pressure" -> "supply_pressure", "Delta-P" -> "delta_p".
std::string NormaliseKey(std::string_view text);

// A header cell or metadata key split into its name and the unit written after it in brackets
// or parentheses: "spool [mm]" -> {"spool", "mm"}, "dP (psi)" -> {"dP", "psi"}, "x" -> {"x", ""}.
// `unit_offset` is the byte offset of the unit inside `text` (0 when there is none).
struct NameAndUnit {
  std::string_view name;
  std::string_view unit;
  std::size_t unit_offset = 0;
};
NameAndUnit SplitNameAndUnit(std::string_view text);

}  // namespace valvemap

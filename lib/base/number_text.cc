#include "base/number_text.h"

#include <charconv>

namespace valvemap {

std::string SignificantDigits(double value, int digits) {
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

std::string SixDigits(double value) { return SignificantDigits(value, 6); }

std::string WithUnit(double value, std::string_view unit, int digits) {
  std::string text = SignificantDigits(value, digits);
  if (!unit.empty() && unit != "1") text.append(" ").append(unit);
  return text;
}

}  // namespace valvemap

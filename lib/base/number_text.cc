#include "base/number_text.h"

#include <charconv>

namespace valvemap {

std::string SixDigits(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 6);
  return std::string(buffer, result.ptr);
}

}  // namespace valvemap

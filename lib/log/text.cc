#include "log/text.h"

namespace valvemap {

std::string_view TrimSpaces(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return text.substr(0, 0);
  const std::size_t last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string NormaliseKey(std::string_view text) {
  std::string normalised;
  for (const char c : text) {
    if (c == ' ' || c == '-' || c == '_') {
      if (!normalised.empty() && normalised.back() != '_') normalised += '_';
    } else {
      normalised += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
  }
  if (!normalised.empty() && normalised.back() == '_') normalised.pop_back();
  return normalised;
}

NameAndUnit SplitNameAndUnit(std::string_view text) {
  const std::string_view trimmed = TrimSpaces(text);
  if (trimmed.size() >= 2 && (trimmed.back() == ']' || trimmed.back() == ')')) {
    const char open = trimmed.back() == ']' ? '[' : '(';
    const std::size_t start = trimmed.rfind(open);
    if (start != std::string_view::npos) {
      const std::string_view inside = trimmed.substr(start + 1, trimmed.size() - start - 2);
      const std::string_view unit = TrimSpaces(inside);
      const std::size_t offset = static_cast<std::size_t>(trimmed.data() - text.data()) + start + 1 +
                                 (unit.empty() ? 0 : static_cast<std::size_t>(unit.data() - inside.data()));
      return {TrimSpaces(trimmed.substr(0, start)), unit, offset};
    }
  }
  return {trimmed, {}, 0};
}

}  // namespace valvemap

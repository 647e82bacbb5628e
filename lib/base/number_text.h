// Numbers in messages, tables and metadata: printf's %g without the locale, the number with its
// unit (every printed number carries one), and printf into a string.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace valvemap {

// "%.<digits>g": SignificantDigits(0.0254, 2) is "0.025", of 1.5e-5 "1.5e-05".
std::string SignificantDigits(double value, int digits);

// Six significant digits: "0.0254", "1.5e-05", "-3.65e+07", "inf", "nan".
std::string SixDigits(double value);

// The number and its unit, "3.45 MPa"; a dimensionless one (unit "" or "1") alone, "0.7".
std::string WithUnit(double value, std::string_view unit, int digits = 6);

// printf into a string of the size it needs: Printf("%.2fmm@%.2fMPa", 1.5, 3.45).
template <typename... Values>
std::string Printf(const char* format, Values... values) {
  std::string text(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, values...)), '\0');
  std::snprintf(text.data(), text.size() + 1, format, values...);
  return text;
}

}  // namespace valvemap

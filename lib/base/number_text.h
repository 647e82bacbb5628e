// Numbers in messages, tables and metadata: printf's %g without the locale, and the number with
// its unit, the way every printed number carries one.
#pragma once

#include <string>
#include <string_view>

namespace valvemap {

// "%.<digits>g": SignificantDigits(0.0254, 2) is "0.025", of 1.5e-5 "1.5e-05".
std::string SignificantDigits(double value, int digits);

// Six significant digits: "0.0254", "1.5e-05", "-3.65e+07", "inf", "nan".
std::string SixDigits(double value);

// The number and its unit, "3.45 MPa"; a dimensionless one (unit "" or "1") alone, "0.7".
std::string WithUnit(double value, std::string_view unit, int digits = 6);

}  // namespace valvemap

// Numbers in messages: six significant digits, as printf's %g prints them, without the locale.
#pragma once

#include <string>

namespace valvemap {

// "0.0254", "1.5e-05", "-3.65e+07", "inf", "nan".
std::string SixDigits(double value);

}  // namespace valvemap

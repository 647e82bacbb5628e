// Percent root squared relative error, the thesis's per-sample accuracy measure (eq 3.15).
#pragma once

#include <cmath>

namespace valvemap {

// %RSRE = 100 sqrt((measured - estimated)^2 / measured^2) = 100 |measured - estimated| /
// |measured| (eq 3.15), in percent. Infinite when measured == 0 (callers drop such samples).
inline double PercentRsre(double measured, double estimated) {
  return 100.0 * std::abs(measured - estimated) / std::abs(measured);
}

}  // namespace valvemap

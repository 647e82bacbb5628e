// The classical turbulent orifice equation (thesis eqs 3.1-3.2), the baseline every valve map
// is compared with: Q = Cd A sqrt(2 dP / rho), A = w x, so Q = (Cd w) x sqrt(2 dP / rho).
// SI: x m, dP Pa, rho kg/m^3, Q m^3/s; Cd w in m (w the orifice gradient, m^2/m).
#pragma once

#include <cmath>

namespace valvemap {

struct TurbulentOrifice {
  double cd_w_m = 0.0;             // discharge coefficient times orifice gradient, m
  double density_kg_per_m3 = 0.0;  // fluid density rho

  // Q in m^3/s (eq 3.2 with A = w x, eq 3.1). Preconditions x_m >= 0, dp_Pa >= 0.
  template <typename T>
  T Flow(const T& x_m, const T& dp_Pa) const {
    using std::sqrt;
    return T(cd_w_m) * x_m * sqrt(T(2.0 / density_kg_per_m3) * dp_Pa);
  }
};

}  // namespace valvemap

#include "export/reference_model_lag.h"

#include <cmath>

namespace valvemap {

double ReferenceModelLag_s(const vm_spool_controller& s) {
  // M = I - A and its inverse by the adjugate (2 x 2).
  const double m00 = 1.0 - s.a[0][0], m01 = -s.a[0][1], m10 = -s.a[1][0], m11 = 1.0 - s.a[1][1];
  const double det = m00 * m11 - m01 * m10;
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return 0.0;
  const auto solve = [&](const double* rhs, double* out) {
    out[0] = (m11 * rhs[0] - m01 * rhs[1]) / det;
    out[1] = (-m10 * rhs[0] + m00 * rhs[1]) / det;
  };
  double v[2], w[2];
  solve(s.b, v);  // (I - A)^-1 B
  solve(v, w);    // (I - A)^-2 B
  const double dc_gain = s.c[0] * v[0] + s.c[1] * v[1];
  const double moment = s.c[0] * w[0] + s.c[1] * w[1];
  if (!(std::abs(dc_gain) > 0.0)) return 0.0;
  const double lag = s.period_s * moment / dc_gain;
  return std::isfinite(lag) && lag > 0.0 ? lag : 0.0;
}

}  // namespace valvemap

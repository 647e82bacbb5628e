// The modified turbulent orifice equation (thesis eq 3.8), the valve map of Ch. 3.
// SI throughout: spool position x in m, pressure drop dP in Pa, flow Q in m^3/s.
//
//   Q = [ (C1 + C2 e^{C3 x}) dP + C4 + C5 e^{C6 x} ] x sqrt(dP)                      (eq 3.8)
//
// i.e. Q = K(x, dP) x sqrt(dP) with K = m(x) dP + b(x) (eqs 3.4-3.5),
// m(x) = C1 + C2 e^{C3 x} [m^3/(s Pa^1.5 m)], b(x) = C4 + C5 e^{C6 x} [m^3/(s Pa^0.5 m)].
// Units of the coefficients: C1, C2 in m^2/(s Pa^1.5); C3, C6 in 1/m; C4, C5 in m^2/(s Pa^0.5).
#pragma once

#include <array>
#include <cmath>

namespace valvemap {

// The coefficients' names in the order of ModifiedOrifice::c (eq 3.8).
inline constexpr std::array<const char*, 6> kCoefficientNames = {"C1", "C2", "C3", "C4", "C5", "C6"};

// The region of the data a model was fitted to; a model is only trusted inside it.
struct OrificeDomain {
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double dp_min_Pa = 0.0;
  double dp_max_Pa = 0.0;
  double q_min_m3_per_s = 0.0;
  double q_max_m3_per_s = 0.0;

  // True when (x, dP) lies inside the fitted rectangle (bounds included).
  bool Contains(double x_m, double dp_Pa) const {
    return x_m >= x_min_m && x_m <= x_max_m && dp_Pa >= dp_min_Pa && dp_Pa <= dp_max_Pa;
  }
};

// Which side of the spool the model describes (the map-fit acceptance, directional data).
//  kPositive: meter-in, x > 0 as recorded.
//  kNegative: meter-out, fitted on |x| of the x < 0 samples (Flow takes |x|, returns Q >= 0).
//  kMirrored: both sides in one fit, on |x| and |Q|.
enum class OrificeBranch { kPositive, kNegative, kMirrored };

// eq 3.8 written once. `c` is anything indexable with C1..C6 (SI); the coefficient and the
// operating-point scalar types may differ (double model with Jet inputs for derivatives in x/dP,
// or Jet coefficients with double data for fitting). Precondition dp >= 0.
template <typename Coefficients, typename X, typename P>
auto ModifiedOrificeFlow(const Coefficients& c, const X& x_m, const P& dp_Pa) {
  using std::exp;
  using std::sqrt;
  const auto slope = c[0] + c[1] * exp(c[2] * x_m);        // m(x), eq 3.6 form
  const auto intercept = c[3] + c[4] * exp(c[5] * x_m);    // b(x), eq 3.7 form
  return (slope * dp_Pa + intercept) * x_m * sqrt(dp_Pa);  // eqs 3.4-3.5, 3.8
}

struct ModifiedOrifice {
  // c[0..5] = C1..C6 of eq 3.8, SI (units above).
  std::array<double, 6> c{};
  OrificeDomain domain;
  OrificeBranch branch = OrificeBranch::kPositive;

  // Flow Q(x, dP) in m^3/s (eq 3.8), T = double or a Ceres Jet. x_m >= 0 is the opening on the
  // model's branch (|x| for kNegative/kMirrored), dp_Pa >= 0. No domain check here: see domain.
  template <typename T>
  T Flow(const T& x_m, const T& dp_Pa) const {
    return ModifiedOrificeFlow(c, x_m, dp_Pa);
  }
};

}  // namespace valvemap

// The thesis's curve-fit route to eq 3.8 (Sec. 3.2.2), used as a start and as a baseline:
//  1. K = Q / (x sqrt(dP)) per point (eq 3.4);
//  2. per spool position a straight line K = m dP + b (eq 3.5, least squares);
//  3. m(x) = C1 + C2 e^{C3 x} and b(x) = C4 + C5 e^{C6 x} fitted to the lines' slopes and
//     intercepts (eqs 3.6-3.7; the exponent by a scan then the simplex, the rest linear).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "orifice/flow_points.h"
#include "orifice/spool_groups.h"

namespace valvemap {

// Scaled exponents a = C x_max (C3, C6 of eq 3.8 in units of 1/x_max) are kept within +-50, in
// the main fit and in this route (e^{-50} ~ 2e-22: a term that vanishes over the whole spool
// range long before this bound is unidentifiable anyway).
inline constexpr double kMaxScaledExponent = 50.0;

struct CurveFitRoute {
  bool available = false;
  std::string note;               // why the route is unavailable
  std::array<double, 6> c{};      // C1..C6, SI
  std::vector<double> x_m;        // spool positions with a line (>= 2 distinct dP)
  std::vector<double> slope;      // m per position, m^2/(s Pa^1.5)
  std::vector<double> intercept;  // b per position, m^2/(s Pa^0.5)
};

// Needs at least three spool positions with two distinct pressure drops each.
CurveFitRoute FitCurveFitRoute(const FlowPoints& points, const SpoolGroups& groups);

}  // namespace valvemap

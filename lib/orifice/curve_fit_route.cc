#include "orifice/curve_fit_route.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "orifice/nelder_mead.h"

namespace valvemap {
namespace {

// Exponents are searched in units of 1/x_max (as in the main fit), within kMaxScaledExponent, on
// a grid this fine before the simplex refines the best grid point.
constexpr double kExponentGridStep = 0.5;

struct OffsetExponential {
  double offset = 0.0, amplitude = 0.0, exponent = 0.0;  // y = offset + amplitude e^{exponent x}
};

// Least squares y = c0 + c1 e^{a xi} for fixed scaled exponent a; returns the sum of squares.
double SolveLinear(const std::vector<double>& xi, const std::vector<double>& y, double a, Eigen::Vector2d* c) {
  Eigen::MatrixXd h(xi.size(), 2);
  Eigen::VectorXd rhs(xi.size());
  for (std::size_t i = 0; i < xi.size(); ++i) {
    h(i, 0) = 1.0;
    h(i, 1) = std::exp(a * xi[i]);
    rhs(i) = y[i];
  }
  *c = h.colPivHouseholderQr().solve(rhs);
  return (h * *c - rhs).squaredNorm();
}

OffsetExponential FitOffsetExponential(const std::vector<double>& x_m, const std::vector<double>& y, double x_scale_m) {
  std::vector<double> xi(x_m.size());
  for (std::size_t i = 0; i < x_m.size(); ++i) xi[i] = x_m[i] / x_scale_m;
  Eigen::Vector2d c;
  double best_a = 0.0, best_cost = std::numeric_limits<double>::infinity();
  for (double a = -kMaxScaledExponent; a <= kMaxScaledExponent; a += kExponentGridStep) {
    if (a == 0.0) continue;  // e^0 = 1 duplicates the offset column
    const double cost = SolveLinear(xi, y, a, &c);
    if (cost < best_cost) {
      best_cost = cost;
      best_a = a;
    }
  }
  NelderMeadOptions options;
  options.initial_step = {kExponentGridStep / 2.0};
  options.lower = {-kMaxScaledExponent};
  options.upper = {kMaxScaledExponent};
  const Expected<NelderMeadResult> refined =
      MinimizeNelderMead([&](const std::vector<double>& a) { return SolveLinear(xi, y, a[0], &c); }, {best_a}, options);
  VALVEMAP_CHECK(refined.has_value());  // the options above are valid for one coordinate
  SolveLinear(xi, y, refined->x[0], &c);
  return {c[0], c[1], refined->x[0] / x_scale_m};
}

}  // namespace

CurveFitRoute FitCurveFitRoute(const FlowPoints& points, const SpoolGroups& groups) {
  CurveFitRoute route;
  const std::size_t g_count = groups.center_m.size();
  // Per group sums for K = m dP + b, centred on the group's mean dP for accuracy.
  std::vector<double> n(g_count, 0.0), sum_dp(g_count, 0.0), sum_k(g_count, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t g = groups.id[i];
    n[g] += 1.0;
    sum_dp[g] += points.dp_Pa[i];
    sum_k[g] += points.q_m3_per_s[i] / (points.x_m[i] * std::sqrt(points.dp_Pa[i]));  // eq 3.4
  }
  std::vector<double> sxx(g_count, 0.0), sxy(g_count, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t g = groups.id[i];
    const double k = points.q_m3_per_s[i] / (points.x_m[i] * std::sqrt(points.dp_Pa[i]));
    const double ddp = points.dp_Pa[i] - sum_dp[g] / n[g];
    sxx[g] += ddp * ddp;
    sxy[g] += ddp * (k - sum_k[g] / n[g]);
  }
  double x_max = 0.0;
  for (std::size_t g = 0; g < g_count; ++g) {
    const double mean_dp = sum_dp[g] / n[g];
    // Two distinct pressure drops: spread above 0.1 % of the mean (not just sensor rounding).
    constexpr double kMinRelativeDpSpread = 1e-3;
    if (n[g] < 2 || sxx[g] <= n[g] * std::pow(kMinRelativeDpSpread * mean_dp, 2)) continue;
    const double m = sxy[g] / sxx[g];
    route.x_m.push_back(groups.center_m[g]);
    route.slope.push_back(m);
    route.intercept.push_back(sum_k[g] / n[g] - m * mean_dp);
    x_max = std::max(x_max, groups.center_m[g]);
  }
  constexpr std::size_t kMinPositions = 3;  // three coefficients per exponential fit
  if (route.x_m.size() < kMinPositions) {
    route.note = "needs >= 3 spool positions with >= 2 distinct dP each, found " + std::to_string(route.x_m.size());
    return route;
  }
  const auto m = FitOffsetExponential(route.x_m, route.slope, x_max);      // eq 3.6
  const auto b = FitOffsetExponential(route.x_m, route.intercept, x_max);  // eq 3.7
  route.c = {m.offset, m.amplitude, m.exponent, b.offset, b.amplitude, b.exponent};
  route.available = true;
  for (double v : route.c) route.available &= std::isfinite(v);
  if (!route.available) route.note = "the exponential fits did not give finite coefficients";
  return route;
}

}  // namespace valvemap

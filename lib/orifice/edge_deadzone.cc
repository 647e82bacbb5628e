#include "orifice/edge_deadzone.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.h"
#include "orifice/spool_groups.h"

namespace valvemap {
namespace {

constexpr const char* kMethod =
    "zero crossing x0 = -a/b of Q/sqrt(dP) = a + b x (eq 3.2, area w (x - x0)) by least squares "
    "through the 3 lowest spool positions held for 10 samples or more; standard error by the delta method";

std::string Mm(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g mm", m * 1e3);
  return text;
}

}  // namespace

EdgeDeadzone EstimateEdgeDeadzone(const FlowPoints& points, const SpoolGroups& groups) {
  EdgeDeadzone d;
  if (points.size() == 0) {
    d.note = "no operating points";
    return d;
  }
  VALVEMAP_CHECK(groups.id.size() == points.size());
  const std::size_t n = groups.center_m.size();
  std::vector<std::size_t> samples(n, 0);
  std::vector<double> k_sum(n, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    samples[groups.id[i]] += points.samples(i);
    k_sum[groups.id[i]] += points.q_m3_per_s[i] / std::sqrt(points.dp_Pa[i]);
  }
  for (std::size_t g = 0; g < n && d.x_m.size() < kDeadzonePositions; ++g) {
    if (samples[g] < kDeadzoneMinSamples) continue;
    d.x_m.push_back(groups.center_m[g]);
    d.k_m3_per_s_Pa05.push_back(k_sum[g] / static_cast<double>(groups.size[g]));
  }
  if (d.x_m.size() < kDeadzonePositions) {
    d.note = "needs at least 3 spool positions held for 10 samples or more, found " + std::to_string(d.x_m.size());
    d.x_m.clear();
    d.k_m3_per_s_Pa05.clear();
    return d;
  }
  // Least squares about the mean x (well conditioned at millimetre openings).
  const double m = static_cast<double>(kDeadzonePositions);
  double x_mean = 0.0, k_mean = 0.0;
  for (std::size_t g = 0; g < kDeadzonePositions; ++g) x_mean += d.x_m[g] / m, k_mean += d.k_m3_per_s_Pa05[g] / m;
  double sxx = 0.0, sxk = 0.0;
  for (std::size_t g = 0; g < kDeadzonePositions; ++g) {
    sxx += (d.x_m[g] - x_mean) * (d.x_m[g] - x_mean);
    sxk += (d.x_m[g] - x_mean) * (d.k_m3_per_s_Pa05[g] - k_mean);
  }
  const double b = sxk / sxx;
  if (!(b > 0.0)) {
    d.note = "Q/sqrt(dP) does not rise with the opening over the 3 lowest spool positions";
    return d;
  }
  const double a = k_mean - b * x_mean;
  double ssr = 0.0;
  for (std::size_t g = 0; g < kDeadzonePositions; ++g) {
    const double r = d.k_m3_per_s_Pa05[g] - (a + b * d.x_m[g]);
    ssr += r * r;
  }
  const double s2 = ssr / (m - 2.0);
  // Covariance of (a, b) for k = a + b x: var b = s2/sxx, var a = s2 (1/m + x_mean^2/sxx),
  // cov(a, b) = -x_mean s2/sxx.
  const double var_b = s2 / sxx;
  const double var_a = s2 * (1.0 / m + x_mean * x_mean / sxx);
  const double cov_ab = -x_mean * s2 / sxx;
  d.opening_m = -a / b;
  const double x0 = d.opening_m;
  d.stderr_m = std::sqrt(std::max(0.0, var_a + x0 * x0 * var_b + 2.0 * x0 * cov_ab)) / b;
  d.available = true;
  return d;
}

nlohmann::ordered_json DeadzoneJson(const EdgeDeadzone& d) {
  nlohmann::ordered_json j;
  j["available"] = d.available;  // without it no opening is written (never a null or NaN)
  if (!d.available) {
    j["note"] = d.note;
    return j;
  }
  j["opening_m"] = d.opening_m;
  j["stderr_m"] = d.stderr_m;
  j["method"] = kMethod;
  j["spool_positions_m"] = d.x_m;
  j["flow_per_root_pressure_m3_per_s_Pa05"] = d.k_m3_per_s_Pa05;
  return j;
}

std::string DeadzoneLine(const EdgeDeadzone& d) {
  if (!d.available) return "deadzone          not estimated: " + d.note + "\n";
  std::string positions;
  for (const double x : d.x_m) positions += (positions.empty() ? "" : ", ") + Mm(x);
  return "deadzone          x0 = " + Mm(d.opening_m) + " +- " + Mm(d.stderr_m) +
         " (standard error): zero crossing of Q/sqrt(dP) against x at " + positions + " (eq 3.2)\n";
}

}  // namespace valvemap

#include "stage/saturation_estimate.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "base/number_text.h"
#include "signal/parameter_covariance.h"

namespace valvemap {
namespace {

struct Knee {
  double value_V = 0.0, se_V = 0.0;
};

// Least squares of y = c + K min(u, knee): (c, K) and the sum of squares.
struct ClampedLine {
  double c = 0.0, k = 0.0, sse = 0.0;
};
ClampedLine FitClampedLine(const std::vector<double>& u, const std::vector<double>& y, double knee) {
  const double n = static_cast<double>(u.size());
  double sz = 0.0, sy = 0.0, szz = 0.0, szy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double z = std::min(u[i], knee);
    sz += z, sy += y[i], szz += z * z, szy += z * y[i], syy += y[i] * y[i];
  }
  ClampedLine line;
  const double denominator = n * szz - sz * sz;
  if (!(denominator > 0.0)) return {sy / n, 0.0, syy - sy * sy / n};
  line.k = (n * szy - sz * sy) / denominator;
  line.c = (sy - line.k * sz) / n;
  line.sse = std::max(syy - line.c * sy - line.k * szy, 0.0);
  return line;
}

// The knee of one ramp's rising-magnitude part, or none when its flat part is too short.
Expected<std::optional<Knee>> RampKnee(const StageRecord& ramp, double min_flat_fraction, double& largest_V) {
  std::vector<double> u, y;
  for (std::size_t i = 1; i < ramp.input.size(); ++i) {
    if (std::abs(ramp.input[i]) <= std::abs(ramp.input[i - 1])) continue;
    u.push_back(std::abs(ramp.input[i]));
    y.push_back(std::copysign(1.0, ramp.input[i]) * ramp.output[i]);  // dP follows the command's sign
  }
  if (u.size() < 10)
    return BadInput(ramp.name + ": a ramp needs at least 10 samples moving away from 0 V, found " +
                    std::to_string(u.size()));
  const double u_max = *std::max_element(u.begin(), u.end());
  largest_V = std::max(largest_V, u_max);
  // Profile over the sampled |V|, keeping 3 samples on each side of the knee.
  std::vector<double> sorted = u;
  std::sort(sorted.begin(), sorted.end());
  double best_knee = sorted.back();
  ClampedLine best = FitClampedLine(u, y, best_knee);
  for (std::size_t j = 3; j + 3 < sorted.size(); ++j) {
    const ClampedLine line = FitClampedLine(u, y, sorted[j]);
    if (line.sse < best.sse) best = line, best_knee = sorted[j];
  }
  const std::size_t flat =
      static_cast<std::size_t>(std::count_if(u.begin(), u.end(), [&](double v) { return v > best_knee; }));
  if (u_max - best_knee < min_flat_fraction * u_max || flat < 3 || !(best.k > 0.0)) return std::optional<Knee>();
  // Gauss-Newton covariance of (c, K, knee): d/dknee of K min(u, knee) is K beyond the knee.
  const std::vector<double> scales = {std::max(std::abs(best.c), best.k * u_max), best.k, u_max};
  Eigen::MatrixXd jacobian(u.size(), 3);
  std::vector<double> residuals(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double z = std::min(u[i], best_knee);
    jacobian.row(static_cast<Eigen::Index>(i)) << scales[0], z * scales[1],
        (u[i] > best_knee ? best.k : 0.0) * scales[2];
    residuals[i] = y[i] - best.c - best.k * z;
  }
  const double inflation = ResidualVarianceInflation({std::span<const double>(residuals)});
  const ParameterCovariance covariance = CovarianceFromScaledJacobian(jacobian.transpose() * jacobian, scales, best.sse,
                                                                      static_cast<double>(u.size()), inflation);
  return std::optional<Knee>(Knee{best_knee, covariance.standard_errors[2]});
}

}  // namespace

Expected<SaturationEstimate> EstimateCommandSaturation(const std::vector<StageRecord>& ramps,
                                                       double min_flat_fraction) {
  if (ramps.empty())
    return SaturationEstimate{std::nullopt, std::nullopt, "no ramp recordings: no command saturation identified"};
  double largest_V = 0.0, weights = 0.0, weighted = 0.0;
  for (const StageRecord& ramp : ramps) {
    Expected<std::optional<Knee>> knee = RampKnee(ramp, min_flat_fraction, largest_V);
    if (!knee) return std::unexpected(knee.error());
    if (!*knee) continue;
    // Inverse-variance mean over the ramps (the up and the down ramp of Fig. 2.17).
    const double w = 1.0 / std::max((*knee)->se_V * (*knee)->se_V, 1e-300);
    weights += w;
    weighted += w * (*knee)->value_V;
  }
  SaturationEstimate estimate;
  if (weights > 0.0) {
    estimate.value = weighted / weights;
    estimate.standard_error = std::sqrt(1.0 / weights);
  } else {
    estimate.note = "the ramps stay within the linear range (|V| up to " + SignificantDigits(largest_V, 3) +
                    " V): no command saturation identified";
  }
  return estimate;
}

SaturationEstimate EstimateSpoolTravel(const std::vector<StageRecord>& steps) {
  if (steps.empty())
    return SaturationEstimate{std::nullopt, std::nullopt, "no step recordings: no spool travel limit identified"};
  constexpr double kMinLevelSigmas = 50.0;  // a held level this far above the noise: the spool moved
  constexpr double kHeldBandSigmas = 4.0;   // the held samples: within this of the level
  // (t95 - t10) / (t50 - t10) of the rise to the held level: 4.9 for an exponential approach
  // (first-order, tau_m of eq 2.34), 2.2 to 3.3 for a spool stopped on its way to 10 to 1.2 times
  // the travel.
  constexpr double kMaxStopShape = 3.5;
  double largest_m = 0.0, weights = 0.0, weighted = 0.0;
  for (const StageRecord& step : steps) {
    std::vector<double> x(step.output.size());
    std::transform(step.output.begin(), step.output.end(), x.begin(), [](double v) { return std::abs(v); });
    if (x.size() < 40) continue;
    for (double v : x) largest_m = std::max(largest_m, v);
    // The held level and the sensor noise from the record's last quarter.
    std::vector<double> tail(x.end() - static_cast<std::ptrdiff_t>(x.size() / 4), x.end());
    const double tail_mean = std::accumulate(tail.begin(), tail.end(), 0.0) / static_cast<double>(tail.size());
    double squares = 0.0;
    for (double v : tail) squares += (v - tail_mean) * (v - tail_mean);
    const double sigma = std::sqrt(squares / static_cast<double>(tail.size() - 1));
    if (!(tail_mean > kMinLevelSigmas * sigma)) continue;
    const auto first_at = [&](double level) {
      return static_cast<double>(std::find_if(x.begin(), x.end(), [&](double v) { return v >= level; }) - x.begin());
    };
    const double t10 = first_at(0.1 * tail_mean), t50 = first_at(0.5 * tail_mean), t95 = first_at(0.95 * tail_mean);
    if (!(t50 > t10) || (t95 - t10) / (t50 - t10) > kMaxStopShape) continue;  // a settled response, no stop
    std::vector<double> held;
    for (std::size_t i = static_cast<std::size_t>(t95); i < x.size(); ++i) {
      if (std::abs(x[i] - tail_mean) <= kHeldBandSigmas * sigma) held.push_back(x[i]);
    }
    if (held.size() < 10) continue;
    const double n = static_cast<double>(held.size());
    const double mean = std::accumulate(held.begin(), held.end(), 0.0) / n;
    double spread = 0.0;
    for (double v : held) spread += (v - mean) * (v - mean);
    const double variance_of_mean = std::max(spread / (n - 1.0) / n, 1e-300);
    weights += 1.0 / variance_of_mean;
    weighted += mean / variance_of_mean;
  }
  SaturationEstimate estimate;
  if (weights > 0.0) {
    estimate.value = weighted / weights;
    estimate.standard_error = std::sqrt(1.0 / weights);
  } else {
    estimate.note = "no step drives the spool into an end stop (|x| up to " + SignificantDigits(largest_m * 1e3, 3) +
                    " mm): no spool travel limit identified";
  }
  return estimate;
}

}  // namespace valvemap

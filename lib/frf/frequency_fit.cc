#include "frf/frequency_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "frf/crossing_frequencies.h"
#include "signal/ceres_summary.h"

namespace valvemap {
namespace {

// Start multipliers on the estimate's time scale, and dead-time fractions of it.
constexpr double kTimeScales[] = {0.3, 1.0, 3.0};
constexpr double kDelayFractions[] = {0.0, 0.3};
constexpr double kMinTimeConstant_s = 1e-7;

struct Target {
  double f_hz;
  std::complex<double> h;
  double weight;  // 1 / sigma
};

// The free parameters (all but the offset) -> the full vector of the stage's model.
std::vector<double> FullParameters(const double* free, std::size_t count) {
  std::vector<double> full(free, free + count);
  full.push_back(0.0);
  return full;
}

std::complex<double> Response(const ProcessModelSpec& spec, const std::vector<double>& full, double f_hz) {
  const LtiResponse response = ProcessResponse(spec, full);
  return ModelResponse(response.g, response.delay_s, f_hz);
}

struct WeightedResidual {
  const ProcessModelSpec& spec;
  const std::vector<Target>& targets;
  std::size_t count;
  bool operator()(double const* const* p, double* residuals) const {
    const std::vector<double> full = FullParameters(p[0], count);
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const std::complex<double> e = (Response(spec, full, targets[k].f_hz) - targets[k].h) * targets[k].weight;
      residuals[2 * k] = e.real();
      residuals[2 * k + 1] = e.imag();
    }
    return true;
  }
};

// Starting values and bounds of the free parameters for time scale `t0` [s] and delay `td` [s].
void Start(const ProcessModelSpec& spec, double gain, double t0, double td, std::vector<double>& start,
           std::vector<double>& lower, std::vector<double>& upper, double longest_s) {
  const double inf = std::numeric_limits<double>::infinity();
  start = {gain};
  lower = {-inf};
  upper = {inf};
  const auto time_constant = [&](double value) {
    start.push_back(value);
    lower.push_back(kMinTimeConstant_s);
    upper.push_back(longest_s);
  };
  if (spec.underdamped) {
    time_constant(t0);
    start.push_back(0.7), lower.push_back(0.0), upper.push_back(1.0);
    if (spec.poles == 3) time_constant(0.1 * t0);
  } else {
    const double spread[] = {1.0, 0.3, 0.1};
    for (int i = 0; i < spec.poles; ++i) time_constant(spread[i] * t0);
  }
  if (spec.zero) time_constant(0.1 * t0);
  if (spec.delay) start.push_back(td), lower.push_back(0.0), upper.push_back(longest_s);
}

}  // namespace

Expected<void> FrequencyFitOptions::Validate() const {
  if (max_iterations < 1) return UsageError("max_iterations: expected at least 1 iteration");
  return {};
}

Expected<FrequencyFit> FitFrequencyResponse(const FrequencyResponseEstimate& estimate, const ProcessModelSpec& spec,
                                            const FrequencyFitOptions& fit_options) {
  if (Expected<void> valid = fit_options.Validate(); !valid) return std::unexpected(valid.error());
  std::vector<Target> targets;
  std::complex<double> mean = 0.0;
  for (const FrequencyPoint& p : estimate.points) {
    if (!p.reliable) continue;
    const std::complex<double> h(p.real(), p.imag());
    targets.push_back({p.f_hz, h, 1.0 / (std::max(p.random_error, kMinRandomError) * std::abs(h))});
    mean += h;
  }
  const std::size_t count = spec.ParameterNames().size() - 1;
  if (targets.size() < count) {
    return BadInput("the estimate has " + std::to_string(targets.size()) + " reliable points, fewer than the " +
                    std::to_string(count) + " free parameters of " + spec.ToString());
  }
  mean /= static_cast<double>(targets.size());

  // The time scale of the starts: the estimate's phase or bandwidth crossing, else the band's
  // geometric middle.
  const CrossingFigures crossings = EstimateCrossings(estimate);
  const double f_scale = crossings.phase_90.found        ? crossings.phase_90.f_hz
                         : crossings.bandwidth_3db.found ? crossings.bandwidth_3db.f_hz
                                                         : std::sqrt(targets.front().f_hz * targets.back().f_hz);
  const double t_scale = 1.0 / (2.0 * std::numbers::pi * f_scale);
  const double longest_s = 100.0 / (2.0 * std::numbers::pi * targets.front().f_hz);
  const double gain = std::abs(targets.front().h) * (targets.front().h.real() >= 0.0 ? 1.0 : -1.0);

  FrequencyFit best;
  best.cost = std::numeric_limits<double>::infinity();
  for (const double scale : kTimeScales) {
    for (const double delay_fraction : kDelayFractions) {
      if (!spec.delay && delay_fraction > 0.0) continue;
      std::vector<double> values, lower, upper;
      Start(spec, gain, scale * t_scale, delay_fraction * t_scale, values, lower, upper, longest_s);
      ceres::Problem problem;
      auto* cost = new ceres::DynamicNumericDiffCostFunction<WeightedResidual, ceres::CENTRAL>(
          new WeightedResidual{spec, targets, count});
      cost->AddParameterBlock(static_cast<int>(count));
      cost->SetNumResiduals(static_cast<int>(2 * targets.size()));
      problem.AddResidualBlock(cost, nullptr, values.data());
      for (std::size_t i = 0; i < count; ++i) {
        if (std::isfinite(lower[i])) problem.SetParameterLowerBound(values.data(), static_cast<int>(i), lower[i]);
        if (std::isfinite(upper[i])) problem.SetParameterUpperBound(values.data(), static_cast<int>(i), upper[i]);
      }
      ceres::Solver::Options options;
      options.linear_solver_type = ceres::DENSE_QR;
      options.max_num_iterations = fit_options.max_iterations;
      options.function_tolerance = 1e-12;
      options.parameter_tolerance = 1e-10;
      options.num_threads = 1;  // deterministic
      ceres::Solver::Summary summary;
      ceres::Solve(options, &problem, &summary);
      if (!summary.IsSolutionUsable() || !(summary.final_cost < best.cost)) continue;
      best.cost = summary.final_cost;
      best.summary = SummaryFromCeres(summary);
      best.model = {spec, FullParameters(values.data(), count)};
    }
  }
  if (!std::isfinite(best.cost))
    return BadInput("the frequency-domain fit of " + spec.ToString() + " found no usable solution");
  double error = 0.0, spread = 0.0;
  for (const Target& t : targets) {
    error += std::norm(Response(spec, best.model.parameters, t.f_hz) - t.h);
    spread += std::norm(t.h - mean);
  }
  best.fit_pct = spread > 0.0 ? 100.0 * (1.0 - std::sqrt(error / spread)) : 0.0;
  return best;
}

}  // namespace valvemap

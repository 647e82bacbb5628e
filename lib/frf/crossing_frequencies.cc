#include "frf/crossing_frequencies.h"

#include <cmath>
#include <functional>
#include <numbers>

namespace valvemap {
namespace {

constexpr double kDbPerNeper = 20.0 / std::numbers::ln10;  // d(20 log10 |H|) / d(ln |H|)
constexpr int kModelPointsPerDecade = 200;
constexpr int kBisections = 60;

// A reliable point as a level in one of the two figures: value and its 1-sigma error.
struct Level {
  double log_f;
  double value;
  double sigma;
};

// First crossing of `target` (sigma `target_sigma`, correlated with nothing else) going up the
// levels, linear in log10 f; the uncertainty by first-order propagation of the two bracketing
// levels' and the target's errors.
CrossingFrequency Interpolate(const std::vector<Level>& levels, double target, double target_sigma) {
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
    const Level& a = levels[i];
    const Level& b = levels[i + 1];
    if ((a.value - target) * (b.value - target) > 0.0 || a.value == b.value) continue;
    const double t = (target - a.value) / (b.value - a.value);
    const double dx = b.log_f - a.log_f;
    const double log_f = a.log_f + t * dx;
    const double per_level = dx / (b.value - a.value);  // d log_f / d target
    const double sigma_log_f = std::abs(per_level) * std::sqrt(std::pow((1.0 - t) * a.sigma, 2) +
                                                               std::pow(t * b.sigma, 2) + std::pow(target_sigma, 2));
    const double f = std::pow(10.0, log_f);
    return {true, f, f * std::numbers::ln10 * sigma_log_f};
  }
  return {};
}

// Bisection on a continuous function of f with a sign change on [lo, hi] (log-spaced midpoints).
double Bisect(const std::function<double(double)>& fn, double lo, double hi) {
  double f_lo = fn(lo);
  for (int i = 0; i < kBisections; ++i) {
    const double mid = std::sqrt(lo * hi);
    const double f_mid = fn(mid);
    if ((f_mid > 0.0) == (f_lo > 0.0))
      lo = mid, f_lo = f_mid;
    else
      hi = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

std::complex<double> ModelResponse(const TransferFunction& g, double delay_s, double f_hz) {
  const std::complex<double> s(0.0, 2.0 * std::numbers::pi * f_hz);
  const auto polynomial = [&](const std::vector<double>& c) {
    std::complex<double> value = 0.0;
    for (const double coefficient : c) value = value * s + coefficient;
    return value;
  };
  return polynomial(g.numerator) / polynomial(g.denominator) * std::exp(-s * delay_s);
}

double ReferencePhase_rad(const FrequencyResponseEstimate& estimate) {
  for (const FrequencyPoint& p : estimate.points) {
    if (p.reliable) return std::numbers::pi * std::round(p.phase_rad / std::numbers::pi);
  }
  return 0.0;
}

CrossingFigures EstimateCrossings(const FrequencyResponseEstimate& estimate) {
  std::vector<Level> magnitude, phase;
  const double phase_reference = ReferencePhase_rad(estimate);
  for (const FrequencyPoint& p : estimate.points) {
    if (!p.reliable) continue;
    const double log_f = std::log10(p.f_hz);
    magnitude.push_back({log_f, 20.0 * std::log10(p.magnitude), kDbPerNeper * p.random_error});
    phase.push_back({log_f, (p.phase_rad - phase_reference) * kRadian_deg, p.random_error * kRadian_deg});
  }
  CrossingFigures figures;
  if (magnitude.size() < 2) return figures;
  figures.bandwidth_3db = Interpolate(magnitude, magnitude.front().value - kBandwidthDrop_dB, magnitude.front().sigma);
  figures.phase_90 = Interpolate(phase, -kPhaseLag_deg, 0.0);
  return figures;
}

CrossingFigures ModelCrossings(const TransferFunction& g, double delay_s, double f_min_hz, double f_max_hz) {
  const double dc = g.DcGain();
  VALVEMAP_CHECK(std::isfinite(dc) && dc != 0.0);
  const double dc_phase = dc > 0.0 ? 0.0 : std::numbers::pi;
  const double ratio = std::pow(10.0, 1.0 / kModelPointsPerDecade);
  // The phase is unwrapped along the grid from the DC phase (the grid is fine enough that no
  // step changes the phase by pi), then each crossing refined by bisection inside its step.
  CrossingFigures figures;
  double previous_arg = std::arg(ModelResponse(g, delay_s, f_min_hz));
  double phase = dc_phase + std::remainder(previous_arg - dc_phase, 2.0 * std::numbers::pi);  // unwrapped at f
  const double magnitude_target = std::abs(dc) * std::pow(10.0, -kBandwidthDrop_dB / 20.0);
  const double phase_target = dc_phase - kPhaseLag_deg / kRadian_deg;
  for (double f = f_min_hz; f < f_max_hz && !(figures.bandwidth_3db.found && figures.phase_90.found);) {
    const double next = f * ratio;
    const std::complex<double> h_next = ModelResponse(g, delay_s, next);
    const double next_phase = phase + std::remainder(std::arg(h_next) - previous_arg, 2.0 * std::numbers::pi);
    if (!figures.bandwidth_3db.found && std::abs(ModelResponse(g, delay_s, f)) >= magnitude_target &&
        std::abs(h_next) < magnitude_target) {
      figures.bandwidth_3db = {
          true, Bisect([&](double x) { return std::abs(ModelResponse(g, delay_s, x)) - magnitude_target; }, f, next),
          0.0};
    }
    if (!figures.phase_90.found && phase >= phase_target && next_phase < phase_target) {
      const double start_arg = previous_arg, start_phase = phase;
      figures.phase_90 = {true,
                          Bisect(
                              [&](double x) {
                                return start_phase +
                                       std::remainder(std::arg(ModelResponse(g, delay_s, x)) - start_arg,
                                                      2.0 * std::numbers::pi) -
                                       phase_target;
                              },
                              f, next),
                          0.0};
    }
    phase = next_phase;
    previous_arg = std::arg(h_next);
    f = next;
  }
  return figures;
}

}  // namespace valvemap

#include "design/controller_design.h"

#include <algorithm>
#include <cmath>

#include "base/number_text.h"
#include "design/step_response.h"

namespace valvemap {
namespace {

// Settling times are read from responses sampled ten times per control period.
constexpr int kSettlingSamplesPerPeriod = 10;
// Followed for at least this long, and for 12 time constants of the slowest pole.
constexpr double kMinimumHorizon_s = 2.0;
constexpr double kHorizonTimeConstants = 12.0;
// A root counts as real when its imaginary part is below this fraction of its modulus.
constexpr double kRealRootTolerance = 1e-9;
// The integrator's zero sits at this fraction of the reference model's dominant pole, slow
// enough to leave the transient to the proportional part.
constexpr double kIntegratorZeroFraction = 0.1;
// Search range of the automatic spool-loop gain [V/m].
constexpr double kMaximumSpoolGain_V_per_m = 1e12;

double Evaluate(const std::vector<double>& p, double s) {
  double value = 0.0;
  for (double coefficient : p) value = value * s + coefficient;
  return value;
}

// p + k q, with q aligned at the constant term.
std::vector<double> AddScaled(std::vector<double> p, const std::vector<double>& q, double k) {
  if (q.size() > p.size()) p.insert(p.begin(), q.size() - p.size(), 0.0);
  const std::size_t offset = p.size() - q.size();
  for (std::size_t i = 0; i < q.size(); ++i) p[offset + i] += k * q[i];
  return p;
}

bool AllReal(const Poles& poles) {
  return std::all_of(poles.begin(), poles.end(),
                     [](const auto& p) { return std::abs(p.imag()) <= kRealRootTolerance * std::abs(p); });
}

bool AllStable(const Poles& poles) {
  return std::all_of(poles.begin(), poles.end(), [](const auto& p) { return p.real() < 0.0; });
}

// Monic polynomial with the given roots (complex ones in conjugate pairs), real coefficients.
std::vector<double> MonicFromRoots(const Poles& roots) {
  std::vector<std::complex<double>> p = {1.0};
  for (const auto& root : roots) {
    std::vector<std::complex<double>> next(p.size() + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      next[i] += p[i];
      next[i + 1] -= p[i] * root;
    }
    p = std::move(next);
  }
  std::vector<double> real;
  for (const auto& c : p) real.push_back(c.real());
  return real;
}

double SettlingHorizon(double dominant_pole) {
  return std::max(kMinimumHorizon_s, kHorizonTimeConstants / std::abs(dominant_pole));
}

// Closed spool loop around `plant` (gain K / den): P only, K P / (den + K P), or PI,
// K (P s + I) / (s den + K (P s + I)).
TransferFunction SpoolLoop(const TransferFunction& plant, double p, double i) {
  const double k = plant.numerator.back();
  if (i == 0.0) return {{k * p}, AddScaled(plant.denominator, {1.0}, k * p)};
  std::vector<double> s_den = plant.denominator;
  s_den.push_back(0.0);
  const std::vector<double> numerator = {k * p, k * i};
  return {numerator, AddScaled(s_den, numerator, 1.0)};
}

// The design as far as it got, marked numerically impossible for `reason`.
ControllerDesign Impossible(ControllerDesign design, std::string reason) {
  design.summary.termination = Termination::kNumericallyImpossible;
  design.summary.message = std::move(reason);
  return design;
}

}  // namespace

Expected<void> ControllerDesignOptions::Validate() const {
  if (!(std::isfinite(pole_rad_s) && pole_rad_s < 0.0)) {
    return BadInput("--pole: expected a negative pole in rad/s, got " + SixDigits(pole_rad_s));
  }
  if (!(std::isfinite(period_s) && period_s > 0.0)) {
    return BadInput("--ts: expected a positive control period in s, got " + SixDigits(period_s));
  }
  const std::pair<const char*, std::optional<double>> gains[] = {{"--reference-plant-gain", reference_plant_gain},
                                                                 {"--loop-gain", loop_gain_V_per_m},
                                                                 {"--spool-gain", spool_gain_V_per_m}};
  for (const auto& [name, value] : gains) {
    if (value && !(std::isfinite(*value) && *value > 0.0)) {
      return BadInput(std::string(name) + ": expected a positive gain, got " + SixDigits(*value));
    }
  }
  if (!(std::isfinite(voltage_limit_V) && voltage_limit_V > 0.0)) {
    return BadInput("voltage limit: expected a positive voltage, got " + SixDigits(voltage_limit_V));
  }
  return {};
}

Expected<ControllerDesign> DesignController(const std::vector<DesignCorner>& corners,
                                            const ControllerDesignOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (corners.empty()) return BadInput("expected at least one corner plant, got none");
  ControllerDesign design;
  design.options = options;

  // 1. Corners scaled to the first corner's leading coefficient; reference plant = their mean
  //    denominator with the mid-range (geometric mean) gain.
  const std::size_t order = corners.front().plant.denominator.size();
  const double lead = corners.front().plant.denominator.front();
  std::vector<double> mean_denominator(order, 0.0);
  double log_gain_sum = 0.0;
  std::vector<TransferFunction> plants;
  for (const DesignCorner& corner : corners) {
    const TransferFunction& g = corner.plant;
    if (g.numerator.size() != 1 || !(g.numerator[0] > 0.0) || g.denominator.size() != order || order < 2 ||
        g.denominator.front() == 0.0) {
      return BadInput("corner '" + corner.name +
                      "': expected a plant K / D(s) with K > 0 and a "
                      "denominator of the same degree (>= 1) as the first corner's");
    }
    if (!g.IsStable()) return BadInput("corner '" + corner.name + "': the open-loop plant is unstable");
    const double scale = lead / g.denominator.front();
    TransferFunction scaled = g;
    for (double& c : scaled.denominator) c *= scale;
    scaled.numerator[0] *= scale;
    for (std::size_t i = 0; i < order; ++i)
      mean_denominator[i] += scaled.denominator[i] / static_cast<double>(corners.size());
    log_gain_sum += std::log(scaled.numerator[0]);
    plants.push_back(std::move(scaled));
  }
  design.reference_plant_gain_given = options.reference_plant_gain.has_value();
  design.reference_plant_gain =
      options.reference_plant_gain.value_or(std::exp(log_gain_sum / static_cast<double>(corners.size())));
  design.reference_plant = {{design.reference_plant_gain}, mean_denominator};

  // 2. Loop gain: given, or placing the dominant pole: D(p) + P K = 0.
  design.loop_gain_given = options.loop_gain_V_per_m.has_value();
  if (design.loop_gain_given) {
    design.loop_gain_V_per_m = *options.loop_gain_V_per_m;
  } else {
    design.loop_gain_V_per_m = -Evaluate(mean_denominator, options.pole_rad_s) / design.reference_plant_gain;
    if (!(design.loop_gain_V_per_m > 0.0)) {
      return BadInput("--pole " + SixDigits(options.pole_rad_s) +
                      " rad/s: no positive loop gain puts a closed-loop pole there");
    }
  }
  const double pk = design.loop_gain_V_per_m * design.reference_plant_gain;
  design.reference_loop = {{pk}, AddScaled(mean_denominator, {1.0}, pk)};
  design.reference_loop_poles = design.reference_loop.Poles();
  if (!AllStable(design.reference_loop_poles)) {
    return Impossible(std::move(design),
                      "the reference loop with P = " + SixDigits(design.loop_gain_V_per_m) + " V/m is unstable");
  }
  if (!design.loop_gain_given &&
      std::abs(design.reference_loop_poles.front() - options.pole_rad_s) > 1e-6 * std::abs(options.pole_rad_s)) {
    return BadInput("--pole " + SixDigits(options.pole_rad_s) +
                    " rad/s: the loop gain placing a pole "
                    "there leaves a slower one at " +
                    SixDigits(design.reference_loop_poles.front().real()) + " rad/s");
  }
  const double fine_step = options.period_s / kSettlingSamplesPerPeriod;
  const double reference_dominant = design.reference_loop_poles.front().real();
  design.reference_loop_settling_time_s =
      SettlingTime(design.reference_loop, fine_step, SettlingHorizon(reference_dominant));

  // 3. Reduction (eq 2.39): drop the fastest pole, keep the DC gain.
  design.dropped_pole = design.reference_loop_poles.back();
  if (std::abs(design.dropped_pole.imag()) > kRealRootTolerance * std::abs(design.dropped_pole)) {
    return Impossible(std::move(design), "the fastest pole of the reference loop is complex: cannot drop it alone");
  }
  design.reference_model_poles.assign(design.reference_loop_poles.begin(), design.reference_loop_poles.end() - 1);
  std::vector<double> reduced = MonicFromRoots(design.reference_model_poles);
  // 4. With the integrator the reference loop is type 1: unit DC gain, same poles.
  const double dc_gain = options.integrator ? 1.0 : design.reference_loop.DcGain();
  design.reference_model = {{dc_gain * reduced.back()}, reduced};
  design.reference_model_settling_time_s =
      SettlingTime(design.reference_model, fine_step, SettlingHorizon(reference_dominant));

  // 5. Exact ZOH at the control period.
  design.discrete = DiscretiseZoh(design.reference_model, options.period_s);

  // 6. Spool-loop gain: given, or the largest keeping every corner's loop free of overshoot.
  design.spool_gain_given = options.spool_gain_V_per_m.has_value();
  const auto all_corners_real = [&](double gain) {
    return std::all_of(plants.begin(), plants.end(), [&](const TransferFunction& g) {
      const Poles poles = SpoolLoop(g, gain, 0.0).Poles();
      return AllReal(poles) && AllStable(poles);
    });
  };
  if (design.spool_gain_given) {
    design.spool_gain_V_per_m = *options.spool_gain_V_per_m;
  } else {
    double lo = 0.0, hi = 1.0;
    while (all_corners_real(hi) && hi < kMaximumSpoolGain_V_per_m) {
      lo = hi;
      hi *= 2.0;
    }
    if (lo == 0.0) return Impossible(std::move(design), "no spool-loop gain keeps the corner loops free of overshoot");
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (all_corners_real(mid) ? lo : hi) = mid;
    }
    design.spool_gain_V_per_m = lo;
  }
  if (options.integrator) {
    design.spool_integral_V_per_m_s =
        kIntegratorZeroFraction * std::abs(reference_dominant) * design.spool_gain_V_per_m;
  }

  // 7. Every corner through the whole controller.
  for (std::size_t i = 0; i < corners.size(); ++i) {
    CornerAnalysis analysis;
    analysis.name = corners[i].name;
    analysis.plant = corners[i].plant;
    const TransferFunction loop = SpoolLoop(plants[i], design.spool_gain_V_per_m, design.spool_integral_V_per_m_s);
    analysis.spool_loop_poles = loop.Poles();
    if (!AllStable(analysis.spool_loop_poles)) {
      std::string reason = "corner '" + analysis.name +
                           "': the spool loop with P = " + SixDigits(design.spool_gain_V_per_m) + " V/m is unstable";
      design.corners.push_back(std::move(analysis));  // its poles, for inspection
      return Impossible(std::move(design), std::move(reason));
    }
    analysis.overall = Multiply(design.reference_model, loop);
    analysis.dominant_pole_rad_s =
        std::max(design.reference_model_poles.front().real(), analysis.spool_loop_poles.front().real());
    analysis.settling_time_s = SettlingTime(analysis.overall, fine_step, SettlingHorizon(analysis.dominant_pole_rad_s));
    analysis.steady_state_ratio = analysis.overall.DcGain();
    design.corners.push_back(std::move(analysis));
  }
  design.summary.termination = Termination::kConverged;
  return design;
}

}  // namespace valvemap

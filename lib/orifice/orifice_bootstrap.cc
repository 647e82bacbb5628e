#include "orifice/orifice_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "signal/noise_source.h"

namespace valvemap {
namespace {

// Draws of one point's residual before a replicate whose Q stays <= 0 there is given up.
constexpr int kMaxDraws = 100;

// Percentile p in [0, 1] of sorted values, linearly interpolated between order statistics
// (Hyndman and Fan type 7).
double Percentile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

Expected<void> OrificeBootstrapOptions::Validate() const {
  if (replicates == 0) return UsageError("bootstrap: expected at least one replicate");
  return {};
}

Expected<OrificeBootstrap> BootstrapModifiedOrifice(const FlowPoints& points, const OrificeFitOptions& options,
                                                    const OrificeFit& fit, const OrificeBootstrapOptions& bootstrap) {
  if (!fit.summary.IsSolutionUsable() || fit.points != points.size()) {
    return BadInput("the bootstrap needs a converged fit of the same points");
  }
  if (Expected<void> valid = bootstrap.Validate(); !valid) return std::unexpected(valid.error());
  OrificeBootstrap result;
  result.replicates = bootstrap.replicates;
  result.seed = bootstrap.seed;

  // The refits: the fitted model as a start, the held and removed coefficients held.
  OrificeFitOptions refit = options;
  refit.user_start = fit.model.c;
  refit.user_start_name = "the fitted model";
  for (int i = 0; i < 6; ++i) {
    if (fit.fixed[i] || fit.removed[i]) refit.fixed[i] = fit.model.c[i];
  }
  const std::vector<double> weight = PointWeights(points, fit.weighting, fit.scales.q_m3_per_s, fit.spread_weights);
  std::vector<double> model_q(points.size());
  for (std::size_t n = 0; n < points.size(); ++n) {
    model_q[n] = ModifiedOrificeFlow(fit.model.c, points.x_m[n], points.dp_Pa[n]);
  }

  std::array<std::vector<double>, 6> estimates;
  FlowPoints replicate = points;
  for (std::size_t k = 0; k < bootstrap.replicates; ++k) {
    NoiseSource noise(bootstrap.seed, k);
    bool positive = true;
    for (std::size_t n = 0; n < points.size() && positive; ++n) {
      // The residual, unweighted, and Q_n solved from its definition (scaled_orifice_problem.h).
      // A point of very low weight (sigma / w_n near 1) can draw a relative residual that no
      // positive Q gives: it is drawn again (a normal truncated to Q > 0), a bounded number of
      // times. Such a point hardly moves the fit, so the truncation hardly moves the intervals.
      double q = 0.0;
      for (int draw = 0; draw < kMaxDraws && !(q > 0.0 && std::isfinite(q)); ++draw) {
        const double r = fit.residual_sigma * noise.Normal() / weight[n];
        q = fit.weighting == Weighting::kRelative ? model_q[n] / (1.0 + r) : model_q[n] - r * fit.scales.q_m3_per_s;
      }
      positive = q > 0.0 && std::isfinite(q);
      replicate.q_m3_per_s[n] = q;
    }
    if (!positive) {  // the fit takes Q > 0 only: such a replicate counts as a failed refit
      ++result.failed_refits;
      continue;
    }
    const Expected<OrificeFit> refitted = FitModifiedOrifice(replicate, refit);
    if (!refitted || !refitted->summary.IsSolutionUsable() || refitted->resolution.kind == ResolutionKind::kReduced) {
      ++result.failed_refits;
      continue;
    }
    for (int i = 0; i < 6; ++i) estimates[i].push_back(refitted->model.c[i]);
  }

  const std::size_t converged = bootstrap.replicates - result.failed_refits;
  result.valid = converged >= 2;
  for (int i = 0; i < 6; ++i) {
    result.ci95_low[i] = result.ci95_high[i] = fit.model.c[i];
    if (!result.valid) continue;
    std::vector<double>& values = estimates[i];
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(converged);
    double squares = 0.0;
    for (double v : values) squares += (v - mean) * (v - mean);
    result.standard_error[i] = std::sqrt(squares / static_cast<double>(converged - 1));
    std::sort(values.begin(), values.end());
    result.ci95_low[i] = Percentile(values, 0.025);
    result.ci95_high[i] = Percentile(values, 0.975);
  }
  return result;
}

}  // namespace valvemap

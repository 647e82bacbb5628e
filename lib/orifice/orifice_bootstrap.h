// Parametric bootstrap of the eq 3.8 map fit: percentile intervals for coefficients whose linear
// (covariance) interval is a poor description, above all the exponents C3 and C6, which enter
// eq 3.8 nonlinearly (Sec. 3.2.3), so their sampling distribution can be skewed or bounded.
//
// Each replicate is a data set simulated from the fitted model at the fit's operating points
// under the noise model the fit assumes (scaled_orifice_problem.h): the residual
// r_n = w_n (Q_model / Q_n - 1) (relative) or w_n (Q_model - Q_n) / q_s (absolute) is Gaussian
// with the fit's residual sigma, the weights w_n the fit's own (orifice_fit.h PointWeights). It is
// refitted by FitModifiedOrifice with the fitted coefficients as an extra start and the
// coefficients the fit held or removed held as they were. A refit that does not converge to an
// identifiable optimum of the same model is counted in `failed_refits`, never averaged.
// Replicate k draws from NoiseSource(seed, k): the same seed gives the same numbers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "base/error.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_fit.h"

namespace valvemap {

struct OrificeBootstrapOptions {
  std::size_t replicates = 200;
  std::uint64_t seed = 1;
  // kUsage error naming the bad field.
  Expected<void> Validate() const;
};

struct OrificeBootstrap {
  std::size_t replicates = 0;
  std::uint64_t seed = 0;
  std::size_t failed_refits = 0;
  // Over the converged refits, SI; a held or removed coefficient: SE 0, interval its value.
  // Meaningful when at least two refits converged (`valid`).
  bool valid = false;
  std::array<double, 6> standard_error{};         // sample standard deviation (N - 1)
  std::array<double, 6> ci95_low{}, ci95_high{};  // 2.5 % and 97.5 % percentiles (linear interpolation)
};

// The bootstrap of `fit`, a converged fit of `points` under `options` (else kBadInput).
Expected<OrificeBootstrap> BootstrapModifiedOrifice(const FlowPoints& points, const OrificeFitOptions& options,
                                                    const OrificeFit& fit, const OrificeBootstrapOptions& bootstrap);

}  // namespace valvemap

// Standard errors and 95 % confidence intervals of least-squares parameters, one route for every
// fit of the toolkit: the Gauss-Newton covariance
//   Cov = s^2 F D (D J^T J D)^{-1} D,   s^2 = sum r^2 / (N - p),
// with D = diag(scales) the parameters' scales (the scaled Jacobian J D of
// signal/identifiability.h: inverting it scaled keeps parameters of very different magnitude,
// a gain of 1e5 Pa/V beside a time constant of 5e-3 s, from losing their directions to the
// round-off threshold of an unscaled inverse) and F >= 1 the variance inflation of correlated
// residuals. Intervals are +-t_{0.975}(dof) SE with dof = N / F - p degrees of freedom.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

namespace valvemap {

struct ParameterCovariance {
  Eigen::MatrixXd covariance;           // in the parameters' own units
  std::vector<double> standard_errors;  // sqrt of its diagonal
  std::vector<double> half_width_95;    // t_{0.975}(dof) x standard error: the 95 % interval is +- this
  double residual_variance = 0.0;       // s^2, residual unit squared
  double samples = 0.0;                 // N
  double variance_inflation = 1.0;      // F (1: white residuals)
  double effective_samples = 0.0;       // N / F
  double dof = 0.0;                     // N / F - p, at least 1
};

// From J^T J of the scaled Jacobian (p x p, full rank: an identifiable fit; programmer error
// otherwise), `scales` (p, parameter = scale x scaled parameter), the residuals' sum of squares
// and their count N > p. `variance_inflation` from ResidualVarianceInflation (1: white).
ParameterCovariance CovarianceFromScaledJacobian(const Eigen::MatrixXd& scaled_jtj, const std::vector<double>& scales,
                                                 double sum_squares, double samples, double variance_inflation = 1.0);

// Variance inflation F = 1 + 2 sum_k rho_k of a least-squares estimate whose residuals are
// correlated, rho_k the residual autocorrelation pooled over the records (each record's own
// lags, weighted by its length), summed from lag 1 while rho_k stays above the 99 % band of
// white noise (2.58 / sqrt(N)). For regressors smooth over the correlation length (step
// responses) this is the ratio N / N_eff of the effective sample size; white residuals give 1.
double ResidualVarianceInflation(const std::vector<std::span<const double>>& residuals);

// Standard errors of figures derived from the parameters, by the delta method: sqrt(g Cov g^T)
// per output of `figures`, g its gradient by central differences with steps of a thousandth of
// each parameter's standard error (parameters with none are held). `uncertainty` covers the
// parameters (its covariance at least parameters.size() square). An output that is not finite
// at the parameters or at a step gets a non-finite error: the caller reports it as undetermined.
std::vector<double> PropagatedStandardErrors(const std::function<std::vector<double>(std::span<const double>)>& figures,
                                             std::span<const double> parameters,
                                             const ParameterCovariance& uncertainty);

// The 0.975 quantile of Student's t with `dof` >= 1 degrees of freedom (exact for 1 and 2, the
// Cornish-Fisher expansion beyond, within 0.1 % from 3 on).
double StudentT975(double dof);

}  // namespace valvemap

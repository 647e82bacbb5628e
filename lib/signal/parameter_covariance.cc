#include "signal/parameter_covariance.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "base/error.h"

namespace valvemap {

double StudentT975(double dof) {
  VALVEMAP_CHECK(dof >= 1.0);
  constexpr double p = 0.975;
  if (dof < 1.5) return std::tan(std::numbers::pi * (p - 0.5));
  if (dof < 2.5) return (2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p));
  // Cornish-Fisher expansion about the normal quantile (Abramowitz and Stegun 26.7.5).
  constexpr double z = 1.959963984540054;
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  const double v = dof;
  return z + (z3 + z) / (4.0 * v) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v) +
         (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / (384.0 * v * v * v) +
         (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) / (92160.0 * v * v * v * v);
}

std::vector<double> PropagatedStandardErrors(const std::function<std::vector<double>(std::span<const double>)>& figures,
                                             std::span<const double> parameters,
                                             const ParameterCovariance& uncertainty) {
  const auto p = static_cast<Eigen::Index>(parameters.size());
  VALVEMAP_CHECK(uncertainty.covariance.rows() >= p && uncertainty.standard_errors.size() >= parameters.size());
  const std::vector<double> at = figures(parameters);
  const auto n = static_cast<Eigen::Index>(at.size());
  Eigen::MatrixXd gradient = Eigen::MatrixXd::Zero(n, p);  // d figure / d parameter
  std::vector<double> shifted(parameters.begin(), parameters.end());
  for (Eigen::Index i = 0; i < p; ++i) {
    const std::size_t index = static_cast<std::size_t>(i);
    const double step = 1e-3 * uncertainty.standard_errors[index];
    if (!(step > 0.0)) continue;
    shifted[index] = parameters[index] + step;
    const std::vector<double> up = figures(shifted);
    shifted[index] = parameters[index] - step;
    const std::vector<double> down = figures(shifted);
    shifted[index] = parameters[index];
    VALVEMAP_CHECK(up.size() == at.size() && down.size() == at.size());
    for (Eigen::Index k = 0; k < n; ++k) {
      gradient(k, i) = (up[static_cast<std::size_t>(k)] - down[static_cast<std::size_t>(k)]) / (2.0 * step);
    }
  }
  const Eigen::MatrixXd covariance = uncertainty.covariance.topLeftCorner(p, p);
  std::vector<double> errors(at.size());
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::VectorXd g = gradient.row(k).transpose();
    const double variance = g.dot(covariance * g);
    errors[static_cast<std::size_t>(k)] = std::isfinite(at[static_cast<std::size_t>(k)]) && std::isfinite(variance)
                                              ? std::sqrt(std::max(0.0, variance))
                                              : std::numeric_limits<double>::quiet_NaN();
  }
  return errors;
}

double ResidualVarianceInflation(const std::vector<std::span<const double>>& residuals) {
  double total = 0.0;
  std::size_t shortest = 0;
  for (const auto& r : residuals) {
    total += static_cast<double>(r.size());
    shortest = shortest == 0 ? r.size() : std::min(shortest, r.size());
  }
  if (total < 4.0 || shortest < 4) return 1.0;
  // Each record's autocorrelation about its own mean, pooled with weight N_record; the means
  // and lag-0 sums once, as every lag needs them.
  std::vector<double> means, c0s;
  for (const auto& r : residuals) {
    double mean = 0.0;
    for (double e : r) mean += e;
    mean /= static_cast<double>(r.size());
    double c0 = 0.0;
    for (double e : r) c0 += (e - mean) * (e - mean);
    means.push_back(mean);
    c0s.push_back(c0);
  }
  auto pooled = [&](std::size_t lag) {
    double sum = 0.0;
    for (std::size_t run = 0; run < residuals.size(); ++run) {
      const std::span<const double> r = residuals[run];
      const double mean = means[run];
      double ck = 0.0;
      for (std::size_t i = lag; i < r.size(); ++i) ck += (r[i] - mean) * (r[i - lag] - mean);
      if (c0s[run] > 0.0) sum += static_cast<double>(r.size()) * ck / c0s[run];
    }
    return sum / total;
  };
  constexpr double kWhiteBand99 = 2.58;
  const double band = kWhiteBand99 / std::sqrt(total);
  double inflation = 1.0;
  for (std::size_t lag = 1; lag < shortest / 2; ++lag) {
    const double rho = pooled(lag);
    if (!(rho > band)) break;
    inflation += 2.0 * rho;
  }
  return inflation;
}

ParameterCovariance CovarianceFromScaledJacobian(const Eigen::MatrixXd& scaled_jtj, const std::vector<double>& scales,
                                                 double sum_squares, double samples, double variance_inflation) {
  const auto p = static_cast<Eigen::Index>(scales.size());
  VALVEMAP_CHECK(p >= 1 && scaled_jtj.rows() == p && scaled_jtj.cols() == p);
  VALVEMAP_CHECK(samples > static_cast<double>(p) && variance_inflation >= 1.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled_jtj);
  VALVEMAP_CHECK(eigen.eigenvalues().minCoeff() > 0.0);
  const Eigen::MatrixXd& v = eigen.eigenvectors();
  const Eigen::MatrixXd inverse = v * eigen.eigenvalues().cwiseInverse().asDiagonal() * v.transpose();
  ParameterCovariance result;
  result.samples = samples;
  result.variance_inflation = variance_inflation;
  result.effective_samples = samples / variance_inflation;
  result.dof = std::max(1.0, result.effective_samples - static_cast<double>(p));
  result.residual_variance = sum_squares / (samples - static_cast<double>(p));
  const Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(scales.data(), p);
  result.covariance = result.residual_variance * variance_inflation * (d.asDiagonal() * inverse * d.asDiagonal());
  const double t = StudentT975(result.dof);
  for (Eigen::Index i = 0; i < p; ++i) {
    const double se = std::sqrt(std::max(0.0, result.covariance(i, i)));
    result.standard_errors.push_back(se);
    result.half_width_95.push_back(t * se);
  }
  return result;
}

}  // namespace valvemap

#include "stage/temperature_factor.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "base/error.h"
#include "stage/thesis_parameters.h"

namespace valvemap {

std::optional<double> TemperatureFactor::At(double temperature_degC) const {
  if (!IsValidAt(temperature_degC)) return std::nullopt;
  return (c2_per_degC2 * temperature_degC + c1_per_degC) * temperature_degC + c0;
}

TemperatureFactor ThesisTemperatureFactor() {
  const auto& tested = thesis::kMainStepTemperatures_degC;
  return {thesis::kTemperatureFactorC2_per_degC2, thesis::kTemperatureFactorC1_per_degC, thesis::kTemperatureFactorC0,
          *std::min_element(std::begin(tested), std::end(tested)),
          *std::max_element(std::begin(tested), std::end(tested))};
}

TemperatureFactor FitTemperatureFactor(std::span<const double> temperatures_degC, std::span<const double> factors) {
  VALVEMAP_CHECK(!temperatures_degC.empty() && temperatures_degC.size() == factors.size());
  const std::set<double> distinct(temperatures_degC.begin(), temperatures_degC.end());
  const int degree = static_cast<int>(std::min<std::size_t>(distinct.size(), 3)) - 1;
  // Centre the temperature for conditioning, then expand back to powers of T.
  const double centre = (*distinct.begin() + *distinct.rbegin()) / 2.0;
  const auto n = static_cast<Eigen::Index>(factors.size());
  Eigen::MatrixXd design(n, degree + 1);
  Eigen::VectorXd target(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double dt = temperatures_degC[static_cast<std::size_t>(i)] - centre;
    for (int p = 0; p <= degree; ++p) design(i, p) = std::pow(dt, p);
    target(i) = factors[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd q = design.colPivHouseholderQr().solve(target);
  const double q0 = q(0), q1 = degree >= 1 ? q(1) : 0.0, q2 = degree >= 2 ? q(2) : 0.0;
  TemperatureFactor factor;
  factor.c2_per_degC2 = q2;
  factor.c1_per_degC = q1 - 2.0 * q2 * centre;
  factor.c0 = q0 - q1 * centre + q2 * centre * centre;
  factor.min_degC = *distinct.begin();
  factor.max_degC = *distinct.rbegin();
  return factor;
}

}  // namespace valvemap

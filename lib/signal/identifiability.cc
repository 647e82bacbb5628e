#include "signal/identifiability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "base/error.h"

namespace valvemap {

Identifiability CheckIdentifiability(const Eigen::MatrixXd& scaled_jtj, const std::vector<std::string>& names) {
  const auto n = static_cast<Eigen::Index>(names.size());
  VALVEMAP_CHECK(n >= 1 && scaled_jtj.rows() == n && scaled_jtj.cols() == n);
  Identifiability id;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled_jtj);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
  id.singular_values.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    id.singular_values[static_cast<std::size_t>(n - 1 - i)] = std::sqrt(std::max(0.0, lambda[i]));
  }
  const double largest = id.singular_values.front();
  id.reciprocal_condition = largest > 0.0 ? id.singular_values.back() / largest : 0.0;
  id.identifiable = std::isfinite(id.reciprocal_condition) && id.reciprocal_condition >= kMinReciprocalCondition;
  id.weakest.assign(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double sigma = std::sqrt(std::max(0.0, lambda[i]));
    if (largest > 0.0 && sigma >= kMinReciprocalCondition * largest) break;
    const Eigen::VectorXd v = eigen.eigenvectors().col(i);
    Eigen::Index lead = 0;
    v.cwiseAbs().maxCoeff(&lead);
    const double sign = v[lead] < 0 ? -1.0 : 1.0;  // deterministic sign: leading term positive
    if (i == 0) {
      for (Eigen::Index k = 0; k < n; ++k) id.weakest[static_cast<std::size_t>(k)] = sign * v[k];
    }
    std::ostringstream direction;
    direction.precision(2);
    for (Eigen::Index k = 0; k < n; ++k) {
      constexpr double kShownComponent = 0.1;
      if (std::abs(v[k]) < kShownComponent) continue;
      if (direction.tellp() > 0) direction << " ";
      direction << std::showpos << std::fixed << sign * v[k] << std::noshowpos << " "
                << names[static_cast<std::size_t>(k)];
    }
    id.unidentifiable += (id.unidentifiable.empty() ? "" : "; ") + direction.str();
  }
  return id;
}

}  // namespace valvemap

#include "orifice/map_uncertainty.h"

#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace valvemap {
namespace {

// Q and its derivatives in C1..C6 (v[0..5]) and in x (v[6]).
ceres::Jet<double, 7> FlowJet(const ModifiedOrifice& model, double x_m, double dp_Pa) {
  using Jet = ceres::Jet<double, 7>;
  std::array<Jet, 6> c;
  for (int j = 0; j < 6; ++j) c[static_cast<std::size_t>(j)] = Jet(model.c[static_cast<std::size_t>(j)], j);
  return ModifiedOrificeFlow(c, Jet(x_m, 6), dp_Pa);
}

double CoefficientVariance(const ceres::Jet<double, 7>& q, const Matrix6& covariance) {
  const Eigen::Matrix<double, 6, 1> g = q.v.head<6>();
  return std::max(0.0, g.dot(covariance * g));
}

}  // namespace

double FlowVariance(const ModifiedOrifice& model, const Matrix6& covariance, double x_m, double dp_Pa) {
  return CoefficientVariance(FlowJet(model, x_m, dp_Pa), covariance);
}

double PredictionHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double noise_m3_per_s,
                             double x_m, double dp_Pa) {
  return kNormal975 * std::sqrt(FlowVariance(model, covariance, x_m, dp_Pa) + noise_m3_per_s * noise_m3_per_s);
}

std::optional<double> SpoolHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double x_m, double dp_Pa) {
  const ceres::Jet<double, 7> q = FlowJet(model, x_m, dp_Pa);
  const double gain = q.v[6];  // dQ/dx [m^2/s]
  if (!(gain > 0.0)) return std::nullopt;
  return kNormal975 * std::sqrt(CoefficientVariance(q, covariance)) / gain;
}

}  // namespace valvemap

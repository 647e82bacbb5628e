#include "orifice/map_uncertainty.h"

#include <ceres/jet.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "signal/parameter_covariance.h"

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

double PredictionHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double noise_m3_per_s, double x_m,
                             double dp_Pa) {
  return kNormal975 * std::sqrt(FlowVariance(model, covariance, x_m, dp_Pa) + noise_m3_per_s * noise_m3_per_s);
}

std::optional<double> SpoolHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double x_m,
                                       double dp_Pa) {
  const ceres::Jet<double, 7> q = FlowJet(model, x_m, dp_Pa);
  const double gain = q.v[6];  // dQ/dx [m^2/s]
  if (!(gain > 0.0)) return std::nullopt;
  return kNormal975 * std::sqrt(CoefficientVariance(q, covariance)) / gain;
}

std::vector<MapFigure> MapFigures(const ModifiedOrifice& model, const std::optional<Matrix6>& covariance) {
  const OrificeDomain& d = model.domain;
  const double x_mid = 0.5 * (d.x_min_m + d.x_max_m), dp_mid = 0.5 * (d.dp_min_Pa + d.dp_max_Pa);
  std::vector<MapFigure> figures{
      {"rated_flow_m3_per_s", "rated flow (largest fitted opening and drop)", d.x_max_m, d.dp_max_Pa,
       model.Flow(d.x_max_m, d.dp_max_Pa), std::numeric_limits<double>::quiet_NaN()},
      {"flow_gain_m2_per_s", "flow gain dQ/dx (domain centre)", x_mid, dp_mid, FlowJet(model, x_mid, dp_mid).v[6],
       std::numeric_limits<double>::quiet_NaN()}};
  if (!covariance) return figures;
  figures[0].half_width_95 = kNormal975 * std::sqrt(FlowVariance(model, *covariance, d.x_max_m, d.dp_max_Pa));
  ParameterCovariance uncertainty;
  uncertainty.covariance = *covariance;
  for (int i = 0; i < 6; ++i) uncertainty.standard_errors.push_back(std::sqrt(std::max(0.0, (*covariance)(i, i))));
  const auto gain = [&](std::span<const double> c) {
    ModifiedOrifice shifted = model;
    std::copy(c.begin(), c.end(), shifted.c.begin());
    return std::vector<double>{FlowJet(shifted, x_mid, dp_mid).v[6]};
  };
  figures[1].half_width_95 = kNormal975 * PropagatedStandardErrors(gain, model.c, uncertainty)[0];
  return figures;
}

}  // namespace valvemap

// What the valve map's coefficient covariance says about its outputs, by the delta method on eq
// 3.8 (first order in the coefficients, Ceres jets for the derivatives):
//   the flow's 95 % prediction band at (x, dP): 1.96 sqrt(g Cov g^T + sigma_new^2), g = dQ/dC,
//     sigma_new the residual scatter of a new reading of typical weight;
//   the spool opening's 95 % confidence half width for a demanded flow at (x, dP):
//     1.96 sqrt(g Cov g^T) / |dQ/dx|, the opening moving as the map would if its coefficients
//     moved within their uncertainty (the implicit function theorem on Q(x, C) = Q_demand).
#pragma once

#include <optional>
#include <vector>

#include "orifice/modified_orifice.h"
#include "orifice/scaled_orifice_problem.h"

namespace valvemap {

// 1.96: the two-sided 95 % normal quantile (N >> 6 readings, as the fit's band).
inline constexpr double kNormal975 = 1.959964;

// g Cov g^T [m^6/s^2]: the variance of eq 3.8's flow at (x_m, dp_Pa) from the coefficients'.
double FlowVariance(const ModifiedOrifice& model, const Matrix6& covariance, double x_m, double dp_Pa);

// The half width [m^3/s] of the 95 % prediction band of a new reading at (x_m, dp_Pa), with
// residual scatter `noise_m3_per_s` (1 sigma) added to the coefficients' part.
double PredictionHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double noise_m3_per_s, double x_m,
                             double dp_Pa);

// The half width [m] of the 95 % confidence interval of the opening x_m the map inverts a flow
// to at dp_Pa; empty where dQ/dx is not positive (no local inverse).
std::optional<double> SpoolHalfWidth95(const ModifiedOrifice& model, const Matrix6& covariance, double x_m,
                                       double dp_Pa);

// Two datasheet figures of the map with their 95 % confidence half widths from the coefficients
// (1.96 sigma; NaN without a covariance): the rated flow, Q at the largest fitted opening and
// pressure drop [m^3/s], and the flow gain dQ/dx at the centre of the fitted domain [m^2/s].
struct MapFigure {
  const char* name;   // the document's, with its unit
  const char* label;  // as printed
  double x_m = 0.0, dp_Pa = 0.0;
  double value = 0.0;
  double half_width_95 = 0.0;
};
std::vector<MapFigure> MapFigures(const ModifiedOrifice& model, const std::optional<Matrix6>& covariance);

}  // namespace valvemap

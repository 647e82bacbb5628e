// Fitting eq 3.8 to static-flow operating points (issue 4), returning the model plus the
// statistics; nothing is modified in place.
//
// Route (each stage reported):
//  1. Starts: the thesis curve-fit route (eqs 3.5-3.7, curve_fit_route.h), the thesis start S0
//     (Sec. 3.2.3) and optionally a user model; all in the scaled units of
//     scaled_orifice_problem.h.
//  2. Downhill simplex (NLopt LN_NELDERMEAD, explicit xtol/ftol/maxeval) over the two scaled
//     exponents (a3, a6), the four linear coefficients solved exactly for each trial (variable
//     projection), on every point when they hold at most `simplex_points` distinct spool
//     readings (an evaluation then costs O(readings), scaled_orifice_problem.h), else on a
//     deterministic stride subsample of `simplex_points` points.
//  3. Ceres Levenberg-Marquardt over all six scaled parameters on every point, with the exact
//     analytic Jacobian. The data enter Ceres through one fused pass per evaluation that forms
//     J^T J, J^T r and the cost (an equivalent 7-residual problem with the same normal
//     equations, see orifice_fit.cc), so Ceres' steps are those of the full problem.
//  4. Identifiability from the singular values of the scaled Jacobian; covariance (Ceres,
//     whitened by the residual variance), standard errors, correlations, a 95 % prediction
//     band; baselines on the same points.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "orifice/curve_fit_route.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/modified_orifice.h"
#include "orifice/nelder_mead.h"
#include "orifice/scaled_orifice_problem.h"
#include "orifice/spool_groups.h"
#include "orifice/thesis_coefficients.h"
#include "orifice/turbulent_orifice.h"

namespace valvemap {

enum class RobustLoss { kNone, kHuber, kCauchy };
enum class FitStatus { kConverged, kNotConverged, kUnidentifiable };

std::string ToString(Weighting weighting);  // "relative" | "absolute"
Expected<Weighting> WeightingFromString(const std::string& text);
std::string ToString(RobustLoss loss);  // "none" | "huber" | "cauchy"
Expected<RobustLoss> RobustLossFromString(const std::string& text);
std::string ToString(FitStatus status);  // "converged" | "not_converged" | "unidentifiable"

struct OrificeFitOptions {
  Weighting weighting = Weighting::kRelative;
  RobustLoss loss = RobustLoss::kNone;
  bool spread_weights = true;  // window points weighted by 1 / (standard error of their mean)
  std::optional<std::array<double, 6>> user_start;  // C1..C6 SI, e.g. from --start model.json
  std::string user_start_name = "file";
  OrificeBranch branch = OrificeBranch::kPositive;   // recorded in the model
  double spool_group_tolerance_m = 1e-5;             // spool positions closer are one position
  std::size_t simplex_points = 4096;  // simplex on all points up to this many distinct x, else
                                      // on a subsample of this many points
  double density_kg_per_m3 = thesis::kOilDensity_kg_per_m3;  // turbulent baseline (eq 3.2)

  Expected<void> Validate() const;  // kUsage error naming the bad field
};

// One start and what the simplex and Ceres made of it.
struct FitStart {
  std::string name;
  bool available = false;
  std::string note;                // why unavailable
  std::array<double, 6> start{};   // SI
  NelderMeadResult simplex;        // over the scaled exponents (a3, a6)
  std::array<double, 6> simplex_c{};  // simplex + linear solve on all points, SI
  double simplex_cost = 0.0;       // sum of squared residuals (scaled units)
  std::array<double, 6> refined_c{};  // after Ceres, SI
  double refined_cost = 0.0;       // sum rho(r^2) after Ceres
  std::string ceres_termination;   // "CONVERGENCE", "NO_CONVERGENCE", "FAILURE", ...
  int ceres_iterations = 0;
};

struct Identifiability {
  std::array<double, 6> singular_values{};  // of the scaled Jacobian, descending
  double reciprocal_condition = 0.0;        // smallest / largest
  bool identifiable = false;
  std::string unidentifiable;  // the weakest direction(s), e.g. "+0.71 C3 -0.70 C6" (scaled)
};

// 95 % prediction band of a new measurement at a grid point of the data domain.
struct BandPoint {
  double x_m = 0.0, dp_Pa = 0.0, q_m3_per_s = 0.0, half_width_m3_per_s = 0.0;
};

struct OrificeFit {
  FitStatus status = FitStatus::kNotConverged;
  std::string message;              // one line: why, for a status other than converged
  ModifiedOrifice model;            // coefficients (best start), domain, branch
  OrificeScales scales;
  Weighting weighting = Weighting::kRelative;
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 0.0;          // Huber/Cauchy parameter a (residual units)
  bool spread_weights = false;      // whether window spreads set the weights
  std::size_t points = 0;
  std::size_t simplex_points = 0;
  std::vector<FitStart> starts;
  std::size_t best_start = 0;
  Identifiability identifiability;
  double residual_sigma = 0.0;      // sqrt(sum rho / (N - 6)); relative weighting: a fraction
  std::optional<Matrix6> covariance;  // SI, whitened; absent when unidentifiable
  std::array<double, 6> standard_error{};  // SI
  Matrix6 correlation = Matrix6::Zero();
  std::vector<BandPoint> band;
  SpoolGroups groups;
  FlowMetrics fit, simplex, curve_fit, turbulent;  // on the fitted points
  CurveFitRoute curve_route;
  TurbulentOrifice turbulent_model;  // Cd w fitted
};

// Fits eq 3.8 to `points` (x > 0, dP > 0, Q > 0; at least 7 points, else kBadInput).
// A numerical failure is data (status, message), not an error.
Expected<OrificeFit> FitModifiedOrifice(const FlowPoints& points, const OrificeFitOptions& options);

}  // namespace valvemap

// Fitting eq 3.8 to static-flow operating points (the map-fit acceptance), returning the model plus the
// statistics; nothing is modified in place.
//
// Route (each stage reported):
//  1. Starts: the thesis curve-fit route (eqs 3.5-3.7, curve_fit_route.h), the thesis start S0
//     (Sec. 3.2.3) and optionally a user model; all in the scaled units of
//     scaled_orifice_problem.h.
//  2. Downhill simplex (NLopt LN_NELDERMEAD, explicit xtol/ftol/maxeval) over the two scaled
//     exponents (a3, a6), the four linear coefficients solved exactly for each trial (variable
//     projection), on every point when they hold at most `simplex_points` distinct spool
//     readings (an evaluation then costs O(readings), scaled_orifice_problem.h), else on
//     every point with x binned into `simplex_points` equal bins (ScaledOrificeProblem::Binned:
//     an approximation for the start only; stage 3 works on the exact points).
//  3. Ceres Levenberg-Marquardt over all six scaled parameters on every point, with the exact
//     analytic Jacobian. The data enter Ceres through one fused pass per evaluation that forms
//     J^T J, J^T r and the cost (an equivalent 7-residual problem with the same normal
//     equations, see orifice_fit.cc), so Ceres' steps are those of the full problem.
//  4. Identifiability from the singular values of the scaled Jacobian (signal/identifiability.h);
//     covariance (signal/parameter_covariance.h, whitened by the residual variance), standard errors, correlations, a
//     95 % prediction band; baselines on the same points.
//  5. When the best start's optimum is degenerate (a negligible singular value), the fit does
//     not dead-end: it takes the best identifiable optimum of the other starts, else refits with
//     the huber loss, else fits eq 3.8 with the exponential term the weak singular direction
//     points at removed (C2 = C3 = 0 or C5 = C6 = 0, then both), each re-checked; `resolution`
//     says which. Only when none of these is identifiable does the fit stay unidentifiable.
// Coefficients held by the user (`fixed`, --fix) keep their value in the simplex (the free
// exponents only, the held linear coefficients out of the projection), in Ceres (a
// SubsetManifold), in the covariance (a held coefficient has standard error 0) and in the
// identifiability check (over the free coefficients only).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/parallel_chunks.h"
#include "base/summary.h"
#include "orifice/curve_fit_route.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/modified_orifice.h"
#include "orifice/nelder_mead.h"
#include "orifice/scaled_orifice_problem.h"
#include "orifice/spool_groups.h"
#include "orifice/thesis_coefficients.h"
#include "orifice/turbulent_orifice.h"
#include "signal/identifiability.h"

namespace valvemap {

enum class RobustLoss { kNone, kHuber, kCauchy };
// How a degenerate best optimum was resolved (item 5 of the route above).
enum class ResolutionKind { kNone, kOtherStart, kRobustLoss, kReduced };

std::string ToString(Weighting weighting);  // "relative" | "absolute"
Expected<Weighting> WeightingFromString(const std::string& text);
std::string ToString(RobustLoss loss);  // "none" | "huber" | "cauchy"
Expected<RobustLoss> RobustLossFromString(const std::string& text);
std::string ToString(ResolutionKind kind);  // "none" | "other_start" | "robust_loss" | "reduced"

// C1..C6, SI; an entry with a value is held there (--fix), the others are fitted.
using HeldCoefficients = std::array<std::optional<double>, 6>;

struct OrificeFitOptions {
  Weighting weighting = Weighting::kRelative;
  RobustLoss loss = RobustLoss::kNone;
  bool spread_weights = true;                       // window points weighted by 1 / (standard error of their mean)
  std::optional<std::array<double, 6>> user_start;  // C1..C6 SI, e.g. from --start model.json
  std::string user_start_name = "file";
  OrificeBranch branch = OrificeBranch::kPositive;           // recorded in the model
  double spool_group_tolerance_m = 1e-5;                     // spool positions closer are one position
  std::size_t simplex_points = 4096;                         // simplex on all points up to this many distinct x, else
                                                             // on all points binned into this many bins of x
  double density_kg_per_m3 = thesis::kOilDensity_kg_per_m3;  // turbulent baseline (eq 3.2)
  HeldCoefficients fixed;  // held coefficients (finite; at least one coefficient stays free)
  // Threads for the passes over the points (>= 1); the fit is the same, bit for bit, on any
  // count (ScaledOrificeProblem::set_threads).
  unsigned threads = DefaultThreads();

  Expected<void> Validate() const;  // kUsage error naming the bad field
};

// One start and what the simplex and Ceres made of it.
struct FitStart {
  std::string name;
  bool available = false;
  std::string note;                   // why unavailable
  std::array<double, 6> start{};      // SI
  NelderMeadResult simplex;           // over the scaled exponents (a3, a6)
  std::array<double, 6> simplex_c{};  // simplex + linear solve on all points, SI
  double simplex_cost = 0.0;          // sum of squared residuals (scaled units)
  std::array<double, 6> refined_c{};  // after Ceres, SI
  double refined_cost = 0.0;          // sum rho(r^2) after Ceres
  std::string ceres_termination;      // "CONVERGENCE", "NO_CONVERGENCE", "FAILURE", ...
  int ceres_iterations = 0;
  bool identifiable = false;  // at this start's optimum (over the free coefficients)
};

// What was done about a degenerate best optimum (kind kNone: nothing was needed).
struct Resolution {
  ResolutionKind kind = ResolutionKind::kNone;
  std::string start;                 // the start whose optimum the model is
  std::vector<std::string> removed;  // reduced: the removed coefficients, e.g. {"C2", "C3"}
  std::string reason;                // the best start's degeneracy, as the message would say
};

// 95 % prediction band of a new measurement at a grid point of the data domain.
struct BandPoint {
  double x_m = 0.0, dp_Pa = 0.0, q_m3_per_s = 0.0, half_width_m3_per_s = 0.0;
};

struct OrificeFit {
  // converged, not_converged (Ceres did not converge, or no start gave a finite cost) or
  // unidentifiable, with the reason; iterations and costs (sum of squared scaled residuals,
  // dimensionless) of the best start's Levenberg-Marquardt refinement.
  Summary summary;
  ModifiedOrifice model;  // coefficients (best start), domain, branch
  OrificeScales scales;
  Weighting weighting = Weighting::kRelative;
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 0.0;      // Huber/Cauchy parameter a (residual units)
  bool spread_weights = false;  // whether window spreads set the weights
  std::size_t points = 0;
  std::size_t simplex_points = 0;
  std::vector<FitStart> starts;
  std::size_t best_start = 0;
  Identifiability identifiability;  // at the optimum the model is (over the free coefficients)
  Resolution resolution;
  std::array<bool, 6> fixed{};             // held by the user (--fix)
  std::array<bool, 6> removed{};           // held at 0 by a reduction (the term is not in the model)
  double residual_sigma = 0.0;             // sqrt(sum rho / (N - free)); relative weighting: a fraction
  std::optional<Matrix6> covariance;       // SI, whitened; absent when unidentifiable; held: 0
  std::array<double, 6> standard_error{};  // SI; 0 for a held or removed coefficient
  // Student-t 95 % half widths t_{0.975}(dof) x standard_error (the interval is C_i +- this), SI,
  // and their degrees of freedom N - free (signal/parameter_covariance.h); 0 where the SE is.
  std::array<double, 6> half_width_95{};
  double dof = 0.0;
  Matrix6 correlation = Matrix6::Zero();  // 0 in the rows of held or removed coefficients
  std::vector<BandPoint> band;
  SpoolGroups groups;
  FlowMetrics fit, simplex, curve_fit, turbulent;  // on the fitted points
  CurveFitRoute curve_route;
  TurbulentOrifice turbulent_model;  // Cd w fitted
};

// The residual weights w_n of the fit (scaled_orifice_problem.h), RMS 1: 1 / standard error of
// each window mean in the residual's units when `use_spread`, else 1.
std::vector<double> PointWeights(const FlowPoints& points, Weighting weighting, double q_scale, bool use_spread);

// The residual scatter (1 sigma) of a new reading of typical weight at flow q_m3_per_s [m^3/s]:
// residual_sigma x q for relative weighting, x the flow scale for absolute.
double NewReadingNoise(const OrificeFit& fit, double q_m3_per_s);

// Fits eq 3.8 to `points` (x > 0, dP > 0, Q > 0; at least 7 points, else kBadInput).
// A numerical failure is data (the summary), not an error.
Expected<OrificeFit> FitModifiedOrifice(const FlowPoints& points, const OrificeFitOptions& options);

}  // namespace valvemap

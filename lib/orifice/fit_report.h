// The fit's outputs: the model document (schema valvemap/orifice-model/1, orifice_model_file.h
// lists the fields read back) and the table a person reads. Document fields written here, SI:
//   coefficients.C1..C6, branch, domain.*              (orifice_model_file.h)
//   stderr.C1..C6, covariance[6][6], correlation[6][6]  only when every free coefficient is
//                           identified; 0 in the entries of a held or removed coefficient
//   ci95_half_width.C1..C6, dof  with stderr: the 95 % interval is C +- t(0.975, dof) stderr
//   fixed                   {C3: ...}, the coefficients held by --fix (only when there are any)
//   removed                 ["C2", "C3"], the coefficients of a term a reduction removed (held at
//                           0; only after a reduction)
//   fit.status              "converged" | "not_converged" | "unidentifiable"; fit.message
//   fit.resolution          {kind "other_start" | "robust_loss" | "reduced", start, removed[],
//                            reason}: how a degenerate best optimum was resolved (only then)
//   fit.points, fit.point_kind ("steady-window means" | "samples"), fit.sources[]
//                           {file, rows, windows, points, dropped_dp_rows, dropped_other_rows}
//   fit.weighting           "relative" (r = Q_model/Q_measured - 1) | "absolute" (eq 3.9)
//   fit.loss, fit.loss_scale, fit.spread_weights
//   fit.scaling             {x_scale_m, dp_scale_Pa, q_scale_m3_per_s, description}
//   fit.residual_sigma      sqrt(sum rho(r^2) / (N - free coefficients)), residual units
//   fit.rmse_m3_per_s, fit.mean_rsre_pct, fit.max_rsre_pct (eq 3.15), fit.r_squared
//   fit.per_spool[]         {x_m, points, mean_rsre_pct, turbulent_mean_rsre_pct}
//   fit.identifiability     {singular_values[6, or one per free coefficient], reciprocal_condition,
//                            identifiable, weakest_direction} at the model's optimum
//   fit.starts[]            {name, available, note, start.C1.., simplex{termination,
//                            evaluations, cost}, ceres{termination, iterations, cost},
//                            coefficients.C1..}; fit.best_start
//   fit.prediction_band     {level, max_half_width_pct, points[] {x_m, dp_Pa, q_m3_per_s,
//                            half_width_m3_per_s}}
//   baselines.{turbulent_orifice, curve_fit, nelder_mead, nelder_mead_ceres}
//                           {rmse_m3_per_s, mean_rsre_pct, max_rsre_pct, r_squared, ...}
//   baselines.turbulent_orifice.cd_w_m, .density_kg_per_m3; baselines.curve_fit.available
//   comparison              {turbulent_over_modified_mean_rsre, modified_beats_turbulent_3x}
//   flow_source             meter or displacement (orifice/flow_source.h; added by valvemap fit)
//   bootstrap               {replicates, seed, failed_refits, stderr.C1..C6, ci95_low.C1..C6,
//                           ci95_high.C1..C6} (orifice_bootstrap.h; only with --bootstrap; the
//                           statistics only when at least two refits converged)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orifice/flow_points.h"
#include "orifice/orifice_bootstrap.h"
#include "orifice/orifice_fit.h"

namespace valvemap {

// `samples`: the points are single samples (--samples), else steady-window means.
nlohmann::ordered_json FitDocument(const OrificeFit& fit, const std::vector<FlowPointSource>& sources, bool samples);

std::string FitTable(const OrificeFit& fit, const std::vector<FlowPointSource>& sources, bool samples);

// The document's `bootstrap` member.
nlohmann::ordered_json BootstrapDocument(const OrificeBootstrap& bootstrap);

// Per coefficient the linear 95 % interval (C +- t(0.975, dof) SE) beside the bootstrap's
// percentile interval and SE, with units.
std::string BootstrapTable(const OrificeFit& fit, const OrificeBootstrap& bootstrap);

}  // namespace valvemap

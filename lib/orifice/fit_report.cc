#include "orifice/fit_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "base/json_document.h"
#include "base/number_text.h"
#include "orifice/map_uncertainty.h"
#include "orifice/orifice_model_file.h"

namespace valvemap {
namespace {

constexpr std::array<const char*, 6> kUnits = {"m^2/(s Pa^1.5)", "m^2/(s Pa^1.5)", "1/m",
                                               "m^2/(s Pa^0.5)", "m^2/(s Pa^0.5)", "1/m"};
// The map-fit acceptance: the modified equation must beat the classical orifice's mean %RSRE by this factor.
constexpr double kRequiredImprovement = 3.0;

nlohmann::ordered_json MetricsJson(const FlowMetrics& m) {
  return {{"rmse_m3_per_s", m.rmse_m3_per_s},
          {"mean_rsre_pct", m.mean_rsre_pct},
          {"max_rsre_pct", m.max_rsre_pct},
          {"r_squared", m.r_squared}};
}

nlohmann::ordered_json MatrixJson(const Matrix6& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int k = 0; k < 6; ++k) row.push_back(m(i, k));
    rows.push_back(row);
  }
  return rows;
}

// Ratio of the classical orifice's mean %RSRE to the modified equation's; 0 when undefined.
double Improvement(const OrificeFit& fit) {
  return fit.fit.mean_rsre_pct > 0.0 ? fit.turbulent.mean_rsre_pct / fit.fit.mean_rsre_pct : 0.0;
}

double MaxBandPercent(const OrificeFit& fit, const BandPoint** where) {
  double worst = 0.0;
  *where = nullptr;
  for (const BandPoint& b : fit.band) {
    const double pct = b.q_m3_per_s > 0.0 ? 100.0 * b.half_width_m3_per_s / b.q_m3_per_s : 0.0;
    if (pct > worst) {
      worst = pct;
      *where = &b;
    }
  }
  return worst;
}

std::string ScalingDescription(const OrificeFit& fit) {
  return Printf(
      "x / %.6g mm, dP / %.6g MPa, Q / %.6g m^3/s; exponents C3, C6 in units of "
      "1/x_max; C1, C2, C4, C5 scaled to the flow (scaled_orifice_problem.h)",
      fit.scales.x_m * 1e3, fit.scales.dp_Pa * 1e-6, fit.scales.q_m3_per_s);
}

std::string WeightingDescription(const OrificeFit& fit) {
  return fit.weighting == Weighting::kRelative
             ? "relative: r = Q_model / Q_measured - 1 (meter noise a percentage of reading)"
             : "absolute: r = Q_model - Q_measured (thesis eq 3.9)";
}

// The table's line on a degenerate best optimum, empty when there was none.
std::string ResolutionLine(const OrificeFit& fit) {
  const Resolution& r = fit.resolution;
  switch (r.kind) {
    case ResolutionKind::kNone:
      return "";
    case ResolutionKind::kOtherStart:
      return "Resolution: the best start's optimum is degenerate (" + r.reason + "); the model is the optimum of " +
             r.start + "\n";
    case ResolutionKind::kRobustLoss:
      return "Resolution: every start's optimum is degenerate (" + r.reason + "); refitted with the huber loss, " +
             "the model is the optimum of " + r.start + "\n";
    case ResolutionKind::kReduced: {
      std::string removed;
      for (const std::string& name : r.removed) removed += (removed.empty() ? "" : ", ") + name;
      return "Resolution: every start's optimum is degenerate (" + r.reason + "); reduced model with " + removed +
             " removed (held at 0), from " + r.start + "\n";
    }
  }
  VALVEMAP_CHECK(false);
  return {};
}

std::string DeterminedText(const Identifiability& id) {
  return id.singular_values.size() == 6
             ? std::string("all six coefficients determined")
             : "all " + std::to_string(id.singular_values.size()) + " free coefficients determined";
}

}  // namespace

nlohmann::ordered_json FitDocument(const OrificeFit& fit, const std::vector<FlowPointSource>& sources, bool samples) {
  nlohmann::ordered_json document = OrificeModelDocument(fit.model);
  // Only when used, so a fit without them writes the document it always wrote.
  if (std::find(fit.fixed.begin(), fit.fixed.end(), true) != fit.fixed.end()) {
    nlohmann::ordered_json fixed;
    for (int i = 0; i < 6; ++i) {
      if (fit.fixed[i]) fixed[kCoefficientNames[i]] = fit.model.c[i];
    }
    document["fixed"] = fixed;
  }
  if (!fit.resolution.removed.empty()) document["removed"] = fit.resolution.removed;
  if (fit.covariance) {
    document["stderr"] = CoefficientsJson(fit.standard_error);
    document["ci95_half_width"] = CoefficientsJson(fit.half_width_95);
    document["dof"] = fit.dof;
    document["covariance"] = MatrixJson(*fit.covariance);
    document["correlation"] = MatrixJson(fit.correlation);
  }
  nlohmann::ordered_json derived = nlohmann::ordered_json::object();
  for (const MapFigure& figure : MapFigures(fit.model, fit.covariance)) {
    derived[figure.name] = {{"x_m", figure.x_m},
                            {"dp_Pa", figure.dp_Pa},
                            {"value", figure.value},
                            {"half_width_95", std::isfinite(figure.half_width_95) ? nlohmann::json(figure.half_width_95)
                                                                                  : nlohmann::json()}};
  }
  document["derived"] = derived;
  nlohmann::ordered_json f;
  f["status"] = ToString(fit.summary.termination);
  f["message"] = fit.summary.message;
  if (fit.resolution.kind != ResolutionKind::kNone) {
    f["resolution"] = {{"kind", ToString(fit.resolution.kind)},
                       {"start", fit.resolution.start},
                       {"removed", fit.resolution.removed},
                       {"reason", fit.resolution.reason}};
  }
  f["points"] = fit.points;
  f["point_kind"] = samples ? "samples" : "steady-window means";
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const FlowPointSource& s : sources) {
    files.push_back({{"file", s.file},
                     {"rows", s.rows},
                     {"windows", s.windows},
                     {"points", s.points},
                     {"dropped_dp_rows", s.dropped_dp},
                     {"dropped_other_rows", s.dropped_branch}});
  }
  f["sources"] = files;
  f["weighting"] = ToString(fit.weighting);
  f["weighting_description"] = WeightingDescription(fit);
  f["loss"] = ToString(fit.loss);
  f["loss_scale"] = fit.loss_scale;
  f["spread_weights"] = fit.spread_weights;
  f["scaling"] = {{"x_scale_m", fit.scales.x_m},
                  {"dp_scale_Pa", fit.scales.dp_Pa},
                  {"q_scale_m3_per_s", fit.scales.q_m3_per_s},
                  {"description", ScalingDescription(fit)}};
  f["residual_sigma"] = fit.residual_sigma;
  const nlohmann::ordered_json metrics = MetricsJson(fit.fit);
  for (const auto& [key, value] : metrics.items()) f[key] = value;
  nlohmann::ordered_json per_spool = nlohmann::ordered_json::array();
  for (std::size_t g = 0; g < fit.groups.center_m.size(); ++g) {
    per_spool.push_back({{"x_m", fit.groups.center_m[g]},
                         {"points", fit.groups.size[g]},
                         {"mean_rsre_pct", fit.fit.per_spool_mean_rsre_pct[g]},
                         {"turbulent_mean_rsre_pct", fit.turbulent.per_spool_mean_rsre_pct[g]}});
  }
  f["per_spool"] = per_spool;
  const Identifiability& id = fit.identifiability;
  f["identifiability"] = {{"singular_values", id.singular_values},
                          {"reciprocal_condition", id.reciprocal_condition},
                          {"identifiable", id.identifiable},
                          {"weakest_direction", id.unidentifiable}};
  nlohmann::ordered_json starts = nlohmann::ordered_json::array();
  for (const FitStart& s : fit.starts) {
    nlohmann::ordered_json start = {{"name", s.name}, {"available", s.available}, {"note", s.note}};
    if (s.available) {
      start["start"] = CoefficientsJson(s.start);
      start["simplex"] = {{"termination", s.simplex.summary.message},
                          {"evaluations", s.simplex.summary.iterations.value_or(0)},
                          {"cost", s.simplex_cost}};
      start["ceres"] = {
          {"termination", s.ceres_termination}, {"iterations", s.ceres_iterations}, {"cost", s.refined_cost}};
      start["coefficients"] = CoefficientsJson(s.refined_c);
    }
    starts.push_back(start);
  }
  f["starts"] = starts;
  f["best_start"] = fit.starts[fit.best_start].name;
  const BandPoint* worst = nullptr;
  const double worst_pct = MaxBandPercent(fit, &worst);
  nlohmann::ordered_json band = nlohmann::ordered_json::array();
  for (const BandPoint& b : fit.band) {
    band.push_back({{"x_m", b.x_m},
                    {"dp_Pa", b.dp_Pa},
                    {"q_m3_per_s", b.q_m3_per_s},
                    {"half_width_m3_per_s", b.half_width_m3_per_s}});
  }
  f["prediction_band"] = {{"level", 0.95}, {"max_half_width_pct", worst_pct}, {"points", band}};
  document["fit"] = f;

  nlohmann::ordered_json baselines;
  baselines["turbulent_orifice"] = MetricsJson(fit.turbulent);
  baselines["turbulent_orifice"]["cd_w_m"] = fit.turbulent_model.cd_w_m;
  baselines["turbulent_orifice"]["density_kg_per_m3"] = fit.turbulent_model.density_kg_per_m3;
  if (fit.curve_route.available) {
    baselines["curve_fit"] = MetricsJson(fit.curve_fit);
    baselines["curve_fit"]["available"] = true;
    baselines["curve_fit"]["coefficients"] = CoefficientsJson(fit.curve_route.c);
  } else {
    baselines["curve_fit"] = {{"available", false}, {"note", fit.curve_route.note}};
  }
  baselines["nelder_mead"] = MetricsJson(fit.simplex);
  baselines["nelder_mead"]["coefficients"] = CoefficientsJson(fit.starts[fit.best_start].simplex_c);
  baselines["nelder_mead_ceres"] = MetricsJson(fit.fit);
  document["baselines"] = baselines;
  document["comparison"] = {{"turbulent_over_modified_mean_rsre", Improvement(fit)},
                            {"modified_beats_turbulent_3x", Improvement(fit) >= kRequiredImprovement}};
  return document;
}

std::string FitTable(const OrificeFit& fit, const std::vector<FlowPointSource>& sources, bool samples) {
  std::ostringstream out;
  out << "valvemap fit: " << fit.points << (samples ? " samples" : " operating points (steady-window means)")
      << " from " << sources.size() << " file(s)\n";
  for (const FlowPointSource& s : sources) {
    out << "  " << s.file << ": " << s.rows << " rows";
    if (!samples) out << ", " << s.windows << " steady windows";
    out << "\n";
  }
  out << "Model: Q = [(C1 + C2 e^{C3 x}) dP + C4 + C5 e^{C6 x}] x sqrt(dP) (thesis eq 3.8), SI; branch "
      << ToString(fit.model.branch) << "\n";
  out << "Weighting: " << WeightingDescription(fit)
      << (fit.spread_weights ? "; points weighted by 1/(standard error of their window mean)" : "") << "\n";
  out << "Loss: " << ToString(fit.loss);
  if (fit.loss != RobustLoss::kNone) out << Printf(" (scale %.3g, residual units)", fit.loss_scale);
  out << "\nScaling: " << ScalingDescription(fit) << "\n";
  out << "Status: " << ToString(fit.summary.termination)
      << (fit.summary.message.empty() ? "" : " - " + fit.summary.message) << "\n";
  out << ResolutionLine(fit) << "\n";

  out << Printf("  %-4s %16s %12s  %s\n", "", "value", "std error", "unit");
  for (int i = 0; i < 6; ++i) {
    const std::string error = fit.removed[i]   ? "removed"
                              : fit.fixed[i]   ? "fixed"
                              : fit.covariance ? Printf("%.2e", fit.standard_error[i])
                                               : "-";
    out << Printf("  %-4s %16.6e %12s  %s\n", kCoefficientNames[i], fit.model.c[i], error.c_str(), kUnits[i]);
  }
  out << "\nStarts (simplex over the scaled exponents with the linear coefficients solved, then Ceres LM):\n";
  for (const FitStart& s : fit.starts) {
    if (!s.available) {
      out << "  " << s.name << ": unavailable (" << s.note << ")\n";
      continue;
    }
    out << Printf("  %s: simplex %s (%d evaluations, cost %.6g) -> Ceres %s (%d iterations, cost %.6g)\n",
                  s.name.c_str(), s.simplex.summary.message.c_str(), s.simplex.summary.iterations.value_or(0),
                  s.simplex_cost, s.ceres_termination.c_str(), s.ceres_iterations, s.refined_cost);
  }
  out << "  best: " << fit.starts[fit.best_start].name << "\n";
  const Identifiability& id = fit.identifiability;
  out << "\nIdentifiability: singular values of the scaled Jacobian";
  for (double v : id.singular_values) out << Printf(" %.3g", v);
  out << Printf(" (smallest/largest %.3g): ", id.reciprocal_condition)
      << (id.identifiable ? DeterminedText(id) : "NOT determined along " + id.unidentifiable) << "\n";

  out << Printf("\nBaselines on the same %zu points: %14s %11s %11s %9s\n", fit.points, "RMSE [m^3/s]", "mean %RSRE",
                "max %RSRE", "R^2");
  auto row = [&](const std::string& name, const FlowMetrics& m) {
    out << Printf("  %-41s %14.4e %10.3f%% %10.3f%% %9.5f\n", name.c_str(), m.rmse_m3_per_s, m.mean_rsre_pct,
                  m.max_rsre_pct, m.r_squared);
  };
  row(Printf("turbulent orifice (Cd w = %.4g m)", fit.turbulent_model.cd_w_m), fit.turbulent);
  if (fit.curve_route.available) {
    row("curve-fit route (eqs 3.5-3.7)", fit.curve_fit);
  } else {
    out << "  curve-fit route: unavailable (" << fit.curve_route.note << ")\n";
  }
  row("Nelder-Mead alone", fit.simplex);
  row("Nelder-Mead + Ceres (the fit)", fit.fit);
  const double improvement = Improvement(fit);
  out << Printf(
      "Modified equation vs classical orifice: mean %%RSRE %.3f%% vs %.3f%%, %.1fx better (%s the 3x acceptance)\n",
      fit.fit.mean_rsre_pct, fit.turbulent.mean_rsre_pct, improvement,
      improvement >= kRequiredImprovement ? "meets" : "does NOT meet");

  out << "\nPer spool position:   x [mm]   points   mean %RSRE fit   turbulent\n";
  for (std::size_t g = 0; g < fit.groups.center_m.size(); ++g) {
    out << Printf("  %22.4f %8zu %15.3f%% %10.3f%%\n", fit.groups.center_m[g] * 1e3, fit.groups.size[g],
                  fit.fit.per_spool_mean_rsre_pct[g], fit.turbulent.per_spool_mean_rsre_pct[g]);
  }
  const BandPoint* worst = nullptr;
  const double worst_pct = MaxBandPercent(fit, &worst);
  if (worst != nullptr) {
    out << Printf(
        "\n95 %% prediction band over the data domain (9 x 9 grid): max half-width %.3f%% of Q "
        "at x = %.4g mm, dP = %.4g MPa (residual sigma %.4g)\n",
        worst_pct, worst->x_m * 1e3, worst->dp_Pa * 1e-6, fit.residual_sigma);
  }
  const std::vector<MapFigure> figures = MapFigures(fit.model, fit.covariance);
  out << Printf("Rated flow at x = %.4g mm, dP = %.4g MPa: %.4g L/min", figures[0].x_m * 1e3, figures[0].dp_Pa * 1e-6,
                figures[0].value * 6e4);
  if (std::isfinite(figures[0].half_width_95))
    out << Printf(" +- %.2g L/min (95 %%, coefficients)", figures[0].half_width_95 * 6e4);
  out << Printf("\nFlow gain dQ/dx at x = %.4g mm, dP = %.4g MPa: %.4g (L/min)/mm", figures[1].x_m * 1e3,
                figures[1].dp_Pa * 1e-6, figures[1].value * 6e4 * 1e-3);
  if (std::isfinite(figures[1].half_width_95)) {
    out << Printf(" +- %.2g (L/min)/mm (95 %%, coefficients)", figures[1].half_width_95 * 6e4 * 1e-3);
  }
  out << "\n";
  return out.str();
}

nlohmann::ordered_json BootstrapDocument(const OrificeBootstrap& bootstrap) {
  nlohmann::ordered_json document = {
      {"replicates", bootstrap.replicates}, {"seed", bootstrap.seed}, {"failed_refits", bootstrap.failed_refits}};
  if (bootstrap.valid) {
    document["stderr"] = CoefficientsJson(bootstrap.standard_error);
    document["ci95_low"] = CoefficientsJson(bootstrap.ci95_low);
    document["ci95_high"] = CoefficientsJson(bootstrap.ci95_high);
  }
  return document;
}

std::string BootstrapTable(const OrificeFit& fit, const OrificeBootstrap& bootstrap) {
  std::string out =
      Printf("\nParametric bootstrap: %zu replicates (seed %llu), %zu failed refits", bootstrap.replicates,
             static_cast<unsigned long long>(bootstrap.seed), bootstrap.failed_refits);
  if (!bootstrap.valid) return out + ": fewer than two refits converged, no bootstrap interval\n";
  out += Printf("\n  %-4s %27s %10s %27s %10s  %s\n", "", "linear 95 % interval", "linear SE",
                "bootstrap 95 % interval", "boot SE", "unit");
  for (int i = 0; i < 6; ++i) {
    const double c = fit.model.c[i], h = fit.half_width_95[i];
    out += Printf("  %-4s [%12.4e, %12.4e] %10.2e [%12.4e, %12.4e] %10.2e  %s\n", kCoefficientNames[i], c - h, c + h,
                  fit.standard_error[i], bootstrap.ci95_low[i], bootstrap.ci95_high[i], bootstrap.standard_error[i],
                  kUnits[i]);
  }
  return out;
}

}  // namespace valvemap

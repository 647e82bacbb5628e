// Output-error fitting of continuous LTI models to sampled records: the model response to the
// recorded input is simulated exactly (stage/lti_simulation.h) and the sum of squared output
// errors over all records is minimised with Ceres (trust region, bounds; Jacobians by central
// differences, because the matrix exponential of the discretisation is not templated on Ceres
// jets). Several records can share parameters (a joint fit) or own some (per-run gains).
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/summary.h"
#include "signal/identifiability.h"
#include "signal/parameter_covariance.h"
#include "stage/fit_quality.h"
#include "stage/transfer_function.h"

namespace valvemap {

// One sampled record: input u and measured output y (same size), sample period ts_s [s].
struct ResponseRecord {
  std::string name;  // for messages and per-run reports (file name)
  std::vector<double> u;
  std::vector<double> y;
  double ts_s = 0.0;
  std::optional<double> rest_input;  // input level the system rested at before the record (default u[0])
};

// One scalar parameter of the model. Bounds keep the model physical (positive time constants
// keep poles stable); the model is only ever evaluated with parameters clamped to them.
struct FitParameter {
  std::string name;  // with its unit, as printed: "tau_s"
  double initial = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool fixed = false;
  // Typical magnitude, the column scale of the Jacobian for the identifiability check and the
  // covariance (signal/identifiability.h); 0: |initial| (1 where that is 0).
  double scale = 0.0;
};

// What a parameter vector means for record `run`: y_sim = G * u (delayed by delay_s) + offset.
struct LtiResponse {
  TransferFunction g;
  double delay_s = 0.0;
  double offset = 0.0;  // unit of y
};
using ResponseModel = std::function<LtiResponse(std::span<const double> parameters, std::size_t run)>;

struct ResponseFitOptions {
  // For each record, the indices of the parameters its response depends on (empty: all).
  std::vector<std::vector<int>> run_parameters;
  int max_iterations = 100;
  // Derivative-free NLopt search (bounded Nelder-Mead on the same cost) before the Ceres solve,
  // for starts that step-response features cannot give (random or chirp inputs).
  bool global_initialisation = false;
  int initialisation_evaluations = 400;
  // Each record's initial state is not rest but estimated: after each simulation from rest the
  // least-squares free response of an initial-state deviation is added (variable projection,
  // FitInitialState), for records cut from a longer run.
  bool initial_state = false;

  // kUsage error naming the problem (run_parameters sizes or indices, iterations).
  Expected<void> Validate(std::size_t parameters, std::size_t records) const;
};

struct ResponseFit {
  std::vector<double> parameters;
  // Whether the data determine the free parameters: the shared singular-value check of the
  // Jacobian scaled by FitParameter::scale, in the parameters' names.
  Identifiability identifiability;
  // Present when identifiable: the whitened Gauss-Newton covariance over all parameters (rows
  // and columns of fixed ones 0) with the residual-correlation inflation and its degrees of
  // freedom (signal/parameter_covariance.h); standard_errors and half_width_95 are its
  // 1-sigma errors and 95 % half widths (0 for fixed parameters).
  std::optional<ParameterCovariance> uncertainty;
  std::optional<std::vector<double>> standard_errors;
  // Per parameter: free and left on a finite bound by the solve (a dead time of 0 s). Its
  // estimate's distribution is one-sided there, so its linear interval does not hold and is not
  // reported; it is held there for the covariance and identifiability of the others.
  std::vector<bool> on_bound;
  std::vector<FitQuality> per_run;
  FitQuality overall;                          // over all records concatenated
  std::vector<std::vector<double>> simulated;  // y_sim per record
  // Present with `uncertainty`: per record and sample, the half width of the 95 % confidence band
  // of y_sim (unit of y), t_{0.975}(dof) sqrt(j Cov j^T) with j the sample's row of the Jacobian
  // at the optimum (the delta method, as MATLAB's showConfidence draws it).
  std::vector<std::vector<double>> simulated_half_width_95;
  // Ceres' outcome (signal/ceres_summary.h): converged, not_converged (max_iterations) or
  // failed, with Ceres' message, iterations and costs (half the sum of squared output errors,
  // unit of y squared). Identifiability is reported above, not here.
  Summary summary;
  std::string solver_report;  // Ceres' own one-line brief report, as documents write it
};

// Fits `parameters` to `records`; the kUsage error of options.Validate for invalid options.
// Preconditions (programmer errors): non-empty records with u.size() == y.size() >= 2, ts_s > 0,
// initial values inside bounds. A fit that does not converge is a summary, not an error.
Expected<ResponseFit> FitResponse(const std::vector<ResponseRecord>& records,
                                  const std::vector<FitParameter>& parameters, const ResponseModel& model,
                                  const ResponseFitOptions& options = {});

// The half width of the 95 % confidence band of a simulated response (unit of y) that was not
// part of the fit (a validation record): t_{0.975}(dof) sqrt(j Cov j^T), j the response's
// sensitivity to the parameters by central differences of `simulate`
// (PropagatedStandardErrors). `uncertainty` covers `parameters`.
std::vector<double> SimulatedHalfWidth95(const std::function<std::vector<double>(std::span<const double>)>& simulate,
                                         std::span<const double> parameters, const ParameterCovariance& uncertainty);

// The simulated response of `model` at `parameters` for record `run` (the same code path).
std::vector<double> SimulateRecord(const ResponseRecord& record, const LtiResponse& response);

// Adds to `simulated` (record's response from rest) the least-squares fit to the record's
// measured minus simulated of the free response c phi^k dx0 of an initial-state deviation dx0
// (stage/lti_simulation.h), and of a constant when `constant`; returns that constant, unit of y.
double FitInitialState(const ResponseRecord& record, const LtiResponse& response, bool constant,
                       std::vector<double>& simulated);

}  // namespace valvemap

#include "stage/primary_step_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "signal/parameter_covariance.h"
#include "stage/gain_law.h"
#include "stage/lti_simulation.h"
#include "stage/primary_static_fit.h"

namespace valvemap {
namespace {

// Smooth step-response shapes for the mains fit to leave alone: the input through first-order
// lags spanning the record's time scales.
std::vector<std::vector<double>> ResponseShapes(const ResponseRecord& record) {
  std::vector<std::vector<double>> shapes{record.u};
  const double duration = record.ts_s * static_cast<double>(record.u.size());
  constexpr int kShapes = 6;
  for (int i = 0; i < kShapes; ++i) {
    const double tau = 2.0 * record.ts_s * std::pow(duration / (4.0 * record.ts_s), i / (kShapes - 1.0));
    shapes.push_back(SimulateResponse({{1.0}, {tau, 1.0}}, record.u, record.ts_s));
  }
  return shapes;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

ResponseRecord ToResponseRecord(const StageRecord& record) {
  return {record.name, record.input, record.output, record.ts_s, std::nullopt};
}

double RestInput(const ResponseRecord& record) {
  const Expected<StepFeatures> features = ExtractStepFeatures(record.u, record.y, record.ts_s, record.name);
  return features ? features->initial_input : record.u.front();
}

Expected<ResponseRecord> PreparePrimaryRecord(const StageRecord& run, const PrimaryStepOptions& options,
                                              MainsEstimate* mains) {
  ResponseRecord record = ToResponseRecord(run);
  if (!options.remove_mains) return record;
  Expected<MainsEstimate> estimate = RemoveMains(record.y, record.ts_s, ResponseShapes(record), options.mains);
  if (!estimate) return std::unexpected(Error{estimate.error().kind, run.name + ": " + estimate.error().message});
  if (mains != nullptr) *mains = *estimate;
  return record;
}

Expected<std::vector<ValidationRun>> ValidatePrimaryStep(const PrimaryStageModel& model,
                                                         const std::vector<StageRecord>& runs,
                                                         const PrimaryStepOptions& options) {
  std::vector<ValidationRun> validation;
  for (const StageRecord& run : runs) {
    if (!run.supply_Pa) return BadInput(run.name + ": no supply pressure, needed for the gain law K_p = a Ps + b");
    Expected<ResponseRecord> record = PreparePrimaryRecord(run, options, nullptr);
    if (!record) return std::unexpected(record.error());
    record->rest_input = RestInput(*record);
    std::vector<double> simulated =
        SimulateRecord(*record, {model.TransferFunctionAt(*run.supply_Pa), model.delay_s, 0.0});
    const FitQuality quality = EvaluateFit(record->y, simulated);
    validation.push_back({std::move(*record), std::move(simulated), quality});
  }
  return validation;
}

Expected<void> PrimaryStepOptions::Validate() const {
  if (remove_mains) {
    if (Expected<void> valid = mains.Validate(); !valid) return valid;
  }
  return features.Validate();
}

Expected<PrimaryStepFit> FitPrimaryStep(const std::vector<StageRecord>& runs, const PrimaryStepOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(!runs.empty());
  PrimaryStepFit result;
  std::vector<double> gains, t63s;
  for (const StageRecord& run : runs) {
    if (!run.supply_Pa && !options.free_gain) {
      return BadInput(run.name +
                      ": no supply pressure (a 'ps' column or '# supply pressure: ...' metadata); "
                      "the gain law K_p = a Ps + b needs it (or use --free-gain)");
    }
    MainsEstimate mains;
    Expected<ResponseRecord> prepared = PreparePrimaryRecord(run, options, &mains);
    if (!prepared) return std::unexpected(prepared.error());
    ResponseRecord record = std::move(*prepared);
    if (options.remove_mains) result.mains.push_back(mains);
    Expected<StepFeatures> features = ExtractStepFeatures(record.u, record.y, record.ts_s, run.name, options.features);
    if (!features) return std::unexpected(features.error());
    record.rest_input = features->initial_input;
    gains.push_back(features->gain);
    t63s.push_back(features->t63_s);
    result.supply_Pa.push_back(run.supply_Pa.value_or(0.0));
    result.records.push_back(std::move(record));
  }

  // What the runs determine of the gain (stage/gain_law.h): a and b need two supply settings.
  const bool all_supplies =
      std::all_of(runs.begin(), runs.end(), [](const StageRecord& run) { return run.supply_Pa.has_value(); });
  const bool separable = all_supplies && GainLawIdentifiability(result.supply_Pa).identifiable;
  enum class Gain { kPerRun, kHeldLaw, kLaw, kOne };
  const Gain form = options.free_gain  ? Gain::kPerRun
                    : options.gain_law ? Gain::kHeldLaw
                    : separable        ? Gain::kLaw
                                       : Gain::kOne;
  std::vector<double> magnitudes;
  for (double g : gains) magnitudes.push_back(std::abs(g));
  const double gain_scale = std::max(Median(magnitudes), std::numeric_limits<double>::min());
  const double mean_supply = std::accumulate(result.supply_Pa.begin(), result.supply_Pa.end(), 0.0) /
                             static_cast<double>(result.supply_Pa.size());

  const double inf = std::numeric_limits<double>::infinity();
  std::vector<FitParameter> parameters;
  switch (form) {
    case Gain::kPerRun:
      for (std::size_t i = 0; i < runs.size(); ++i) {
        std::string name = "gain_";  // piecewise: g++ 12 warns falsely on "..." + std::string
        name += std::to_string(i + 1);
        name += "_Pa_per_V";
        parameters.push_back({name, gains[i], -inf, inf, false, gain_scale});
      }
      break;
    case Gain::kHeldLaw:
      parameters.push_back({"slope_per_V", options.gain_law->slope_per_V, -inf, inf, true});
      parameters.push_back({"offset_Pa_per_V", options.gain_law->offset_Pa_per_V, -inf, inf, true});
      break;
    case Gain::kLaw: {
      const LineFit law = FitLine(result.supply_Pa, gains);
      parameters.push_back({"slope_per_V", law.slope, -inf, inf, false, gain_scale / mean_supply});
      parameters.push_back({"offset_Pa_per_V", law.intercept, -inf, inf, false, gain_scale});
      break;
    }
    case Gain::kOne:
      parameters.push_back({"gain_Pa_per_V", Median(gains), -inf, inf, false, gain_scale});
      break;
  }
  const std::size_t gain_count = parameters.size();
  const double ts = result.records.front().ts_s;
  const double tau0 = std::max(Median(t63s), ts);
  parameters.push_back({"tau_s", tau0, ts / 100.0, 100.0 * tau0});
  const std::size_t tau_index = parameters.size() - 1;
  if (options.delay) parameters.push_back({"delay_s", 0.0, 0.0, tau0, false, tau0});

  const std::vector<double> supply = result.supply_Pa;
  const bool delay = options.delay;
  const ResponseModel model = [=](std::span<const double> p, std::size_t run) {
    const double gain = form == Gain::kPerRun ? p[run] : form == Gain::kOne ? p[0] : p[0] * supply[run] + p[1];
    return LtiResponse{{{gain}, {p[tau_index], 1.0}}, delay ? p[tau_index + 1] : 0.0, 0.0};
  };
  ResponseFitOptions fit_options;
  if (form == Gain::kPerRun) {
    for (std::size_t run = 0; run < runs.size(); ++run) {
      std::vector<int> indices{static_cast<int>(run), static_cast<int>(tau_index)};
      if (delay) indices.push_back(static_cast<int>(tau_index + 1));
      fit_options.run_parameters.push_back(indices);
    }
  }
  Expected<ResponseFit> fitted = FitResponse(result.records, parameters, model, fit_options);
  if (!fitted) return std::unexpected(fitted.error());
  result.fit = std::move(*fitted);
  for (const FitParameter& p : parameters) result.parameter_names.push_back(p.name);

  const std::vector<double>& p = result.fit.parameters;
  const std::optional<ParameterCovariance>& u = result.fit.uncertainty;
  GainLaw& law = result.gain_law;
  law.dof = u ? u->dof : 0.0;
  const double t = u ? StudentT975(u->dof) : 0.0;
  // Gain combination c^T p of the fitted gains (rows `weights` over the first gain_count).
  auto combined_se = [&](const Eigen::VectorXd& weights) {
    if (!u) return 0.0;
    const auto n = static_cast<Eigen::Index>(gain_count);
    return std::sqrt(std::max(0.0, weights.dot(u->covariance.topLeftCorner(n, n) * weights)));
  };
  if (form == Gain::kLaw || form == Gain::kHeldLaw) {
    law.slope_per_V = p[0];
    law.offset_Pa_per_V = p[1];
    law.held = form == Gain::kHeldLaw;
    if (form == Gain::kLaw && u) {
      law.slope_se_per_V = u->standard_errors[0];
      law.offset_se_Pa_per_V = u->standard_errors[1];
      law.slope_half_width_95_per_V = u->half_width_95[0];
      law.offset_half_width_95_Pa_per_V = u->half_width_95[1];
    }
  } else if (form == Gain::kPerRun && separable) {
    // The law through the per-run gains by least squares, its covariance propagated from theirs:
    // (a, b) = L g with L = (X^T X)^{-1} X^T, X = [Ps 1].
    const auto n = static_cast<Eigen::Index>(gain_count);
    Eigen::MatrixXd x(n, 2);
    for (Eigen::Index r = 0; r < n; ++r) x.row(r) << result.supply_Pa[static_cast<std::size_t>(r)], 1.0;
    const Eigen::MatrixXd l = (x.transpose() * x).ldlt().solve(x.transpose());
    const Eigen::Vector2d ab = l * Eigen::Map<const Eigen::VectorXd>(p.data(), n);
    law.slope_per_V = ab[0];
    law.offset_Pa_per_V = ab[1];
    law.slope_se_per_V = combined_se(l.row(0).transpose());
    law.offset_se_Pa_per_V = combined_se(l.row(1).transpose());
    law.slope_half_width_95_per_V = t * law.slope_se_per_V;
    law.offset_half_width_95_Pa_per_V = t * law.offset_se_Pa_per_V;
  } else {  // one supply setting: K_p there (the per-run gains' mean, or the one fitted gain)
    law.separable = false;
    const Eigen::VectorXd mean =
        Eigen::VectorXd::Constant(static_cast<Eigen::Index>(gain_count), 1.0 / static_cast<double>(gain_count));
    law.gain_Pa_per_V = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(gain_count)).dot(mean);
    law.gain_se_Pa_per_V = combined_se(mean);
    law.gain_half_width_95_Pa_per_V = t * law.gain_se_Pa_per_V;
    if (all_supplies) {
      law.supply_Pa = SupplySettings(result.supply_Pa).front();
      law.note = NotSeparableText("step", law.supply_Pa, law.gain_Pa_per_V);
    } else {
      law.note = "a and b are not determined: the runs give no supply pressure; the per-run gains are determined";
    }
  }
  result.model.slope_per_V = law.separable ? law.slope_per_V : 0.0;
  result.model.offset_Pa_per_V = law.separable ? law.offset_Pa_per_V : law.gain_Pa_per_V;
  result.model.tau_s = p[tau_index];
  result.model.delay_s = delay ? p[tau_index + 1] : 0.0;
  const auto [low, high] = std::minmax_element(result.supply_Pa.begin(), result.supply_Pa.end());
  result.model.supply_min_Pa = law.separable ? *low : law.supply_Pa;  // one setting: valid there only
  result.model.supply_max_Pa = law.separable ? *high : law.supply_Pa;
  if (options.gain_law) {  // the held law was identified over its own (static) supply range
    result.model.supply_min_Pa = std::min(*low, options.gain_law->supply_min_Pa);
    result.model.supply_max_Pa = std::max(*high, options.gain_law->supply_max_Pa);
  }
  double largest_step = 0.0;
  for (const ResponseRecord& record : result.records) {
    for (double v : record.u) largest_step = std::max(largest_step, std::abs(v));
  }
  result.model.linear_range_V = options.gain_law ? options.gain_law->linear_range_V : largest_step;
  return result;
}

}  // namespace valvemap

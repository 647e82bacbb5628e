#include "stage/input_output_fit.h"

#include <cmath>
#include <functional>
#include <span>

namespace valvemap {
namespace {

std::vector<double> Simulate(const InputOutputFit& fit, const std::vector<double>& u, const std::vector<double>& y,
                             double ts_s) {
  if (fit.arx) return fit.arx->Simulate(u, y);
  return SimulateRecord({"", u, y, ts_s, std::nullopt}, fit.process->model.ToResponse());
}

std::vector<double> Tail(const std::vector<double>& values, std::size_t first) {
  return {values.begin() + static_cast<std::ptrdiff_t>(first), values.end()};
}

// The 95 % band of a validation simulation `simulate` of the fitted process model, from the
// covariance of its dynamics and first offset; empty when the fit has none.
std::vector<double> ValidationBand(const ProcessFit& fit,
                                   const std::function<std::vector<double>(const ProcessModel&)>& simulate) {
  if (!fit.fit.uncertainty) return {};
  const std::size_t own = fit.model.parameters.size();  // the dynamics and the first offset
  return SimulatedHalfWidth95(
      [&](std::span<const double> parameters) {
        return simulate(ProcessModel{fit.model.spec, {parameters.begin(), parameters.end()}});
      },
      std::span<const double>(fit.fit.parameters).first(own), *fit.fit.uncertainty);
}

}  // namespace

Expected<void> InputOutputFitOptions::Validate() const {
  if (model.starts_with("arx")) {
    if (Expected<ArxOrders> orders = ArxOrdersFromString(model); !orders) return std::unexpected(orders.error());
  } else if (Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(model); !spec) {
    return std::unexpected(spec.error());
  }
  if (split && !(*split > 0.0 && *split < 1.0))
    return UsageError("--split must be between 0 and 1 (the estimation fraction)");
  return {};
}

Expected<InputOutputFit> FitInputOutput(const std::vector<StageRecord>& records,
                                        const std::vector<StageRecord>& validation,
                                        const InputOutputFitOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(!records.empty());
  const StageRecord& first = records.front();
  for (const std::vector<StageRecord>* group : {&records, &validation}) {
    for (const StageRecord& other : *group) {
      if (other.input_unit != first.input_unit || other.output_unit != first.output_unit) {
        return BadInput(other.name + ": input in " + other.input_unit + " and output in " + other.output_unit +
                        ", but " + first.name + " has input in " + first.input_unit + " and output in " +
                        first.output_unit + ": every record must carry the same quantities");
      }
    }
  }
  if (options.split && records.size() > 1) {
    return UsageError("--split cuts one record: give one fitting record, or the validation records with --validate");
  }
  const bool arx = options.model.starts_with("arx");
  if (arx && records.size() > 1)
    return UsageError("an ARX model fits one record: give one, or a process model (p1d, ...)");

  const std::size_t n = first.input.size();
  std::size_t estimation = n;
  if (options.split) {
    estimation = static_cast<std::size_t>(std::floor(*options.split * static_cast<double>(n)));
    if (estimation < 10 || n - estimation < 10) {
      return BadInput(first.name + ": --split " + std::to_string(*options.split) +
                      " leaves fewer than 10 samples on one side (" + std::to_string(n) + " samples)");
    }
  }
  std::vector<ResponseRecord> parts;
  for (const StageRecord& record : records) {
    const auto end = static_cast<std::ptrdiff_t>(options.split ? estimation : record.input.size());
    parts.push_back({record.name,
                     {record.input.begin(), record.input.begin() + end},
                     {record.output.begin(), record.output.begin() + end},
                     record.ts_s,
                     std::nullopt});
  }
  InputOutputFit fit;
  if (arx) {
    Expected<ArxModel> model =
        FitArx(parts.front().u, parts.front().y, *ArxOrdersFromString(options.model), options.offset);
    if (!model) return std::unexpected(Error{model.error().kind, first.name + ": " + model.error().message});
    fit.arx = std::move(*model);
  } else {
    ProcessFitOptions process_options;
    process_options.offset = options.offset;
    process_options.initial_state = records.size() > 1;
    Expected<ProcessFit> process = FitProcessModel(parts, *ProcessModelSpecFromString(options.model), process_options);
    if (!process) return std::unexpected(process.error());
    fit.process = std::move(*process);
  }
  std::vector<double> measured, simulated;
  for (std::size_t run = 0; run < parts.size(); ++run) {
    RecordFit part{parts[run], {}, {}, std::nullopt, {}};
    if (fit.arx) {
      part.simulated = fit.arx->Simulate(part.record.u, part.record.y);
    } else {
      part.simulated = fit.process->fit.simulated[run];
      part.offset = fit.process->offsets[run];
      if (!fit.process->fit.simulated_half_width_95.empty())
        part.half_width_95 = fit.process->fit.simulated_half_width_95[run];
    }
    part.quality = EvaluateFit(part.record.y, part.simulated);
    fit.estimation_samples += part.record.y.size();
    measured.insert(measured.end(), part.record.y.begin(), part.record.y.end());
    simulated.insert(simulated.end(), part.simulated.begin(), part.simulated.end());
    fit.estimation_records.push_back(std::move(part));
  }
  fit.estimation = EvaluateFit(measured, simulated);
  std::vector<std::vector<double>> residuals;
  std::vector<std::span<const double>> residual_views, input_views;
  for (const RecordFit& part : fit.estimation_records) {
    std::vector<double>& e = residuals.emplace_back(part.record.y.size());
    for (std::size_t k = 0; k < e.size(); ++k) e[k] = part.record.y[k] - part.simulated[k];
  }
  for (std::size_t run = 0; run < residuals.size(); ++run) {
    residual_views.emplace_back(residuals[run]);
    input_views.emplace_back(fit.estimation_records[run].record.u);
  }
  fit.residuals = AnalyseResiduals(residual_views, input_views);

  measured.clear();
  simulated.clear();
  if (options.split) {
    const std::vector<double> whole = Simulate(fit, first.input, first.output, first.ts_s);
    RecordFit tail{
        {first.name, Tail(first.input, estimation), Tail(first.output, estimation), first.ts_s, std::nullopt},
        Tail(whole, estimation),
        {},
        std::nullopt,
        {}};
    if (fit.process) {
      tail.offset = fit.process->offsets.front();
      tail.half_width_95 = ValidationBand(*fit.process, [&](const ProcessModel& model) {
        return Tail(
            SimulateRecord({first.name, first.input, first.output, first.ts_s, std::nullopt}, model.ToResponse()),
            estimation);
      });
    }
    tail.quality = EvaluateFit(tail.record.y, tail.simulated);
    fit.validation_source = "split " + std::to_string(*options.split).substr(0, 4) + " of " + first.name +
                            " (samples " + std::to_string(estimation) + ".." + std::to_string(n - 1) + ", 0-based)";
    fit.validation_records.push_back(std::move(tail));
  }
  for (const StageRecord& record : validation) {
    RecordFit check{{record.name, record.input, record.output, record.ts_s, std::nullopt}, {}, {}, std::nullopt, {}};
    if (fit.arx) {
      check.simulated = fit.arx->Simulate(record.input, record.output);
    } else {
      check.simulated = SimulateRecord(check.record, fit.process->model.ToResponse());
      check.offset = fit.process->model.offset() +
                     FitInitialState(check.record, fit.process->model.ToResponse(), options.offset, check.simulated);
      check.half_width_95 = ValidationBand(*fit.process, [&](const ProcessModel& model) {
        std::vector<double> response = SimulateRecord(check.record, model.ToResponse());
        FitInitialState(check.record, model.ToResponse(), options.offset, response);
        return response;
      });
    }
    check.quality = EvaluateFit(check.record.y, check.simulated);
    fit.validation_source += (fit.validation_source.empty() ? "" : ", ") + record.name;
    fit.validation_records.push_back(std::move(check));
  }
  for (const RecordFit& check : fit.validation_records) {
    fit.validation_samples += check.record.y.size();
    measured.insert(measured.end(), check.record.y.begin(), check.record.y.end());
    simulated.insert(simulated.end(), check.simulated.begin(), check.simulated.end());
  }
  if (!fit.validation_records.empty()) fit.validation = EvaluateFit(measured, simulated);
  return fit;
}

}  // namespace valvemap

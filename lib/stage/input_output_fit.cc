#include "stage/input_output_fit.h"

#include <cmath>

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

}  // namespace

Expected<void> InputOutputFitOptions::Validate() const {
  if (model.starts_with("arx")) {
    if (Expected<ArxOrders> orders = ArxOrdersFromString(model); !orders) return std::unexpected(orders.error());
  } else if (Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(model); !spec) {
    return std::unexpected(spec.error());
  }
  if (split && !(*split > 0.0 && *split < 1.0)) return UsageError("--split must be between 0 and 1 (the estimation fraction)");
  return {};
}

Expected<InputOutputFit> FitInputOutput(const StageRecord& record, const std::optional<StageRecord>& validation,
                                        const InputOutputFitOptions& options) {
  VALVEMAP_CHECK(options.Validate().has_value());
  const std::size_t n = record.input.size();
  std::size_t estimation = n;
  if (options.split) {
    estimation = static_cast<std::size_t>(std::floor(*options.split * static_cast<double>(n)));
    if (estimation < 10 || n - estimation < 10) {
      return BadInput(record.name + ": --split " + std::to_string(*options.split) + " leaves fewer than 10 samples on one side (" +
                      std::to_string(n) + " samples)");
    }
  }
  InputOutputFit fit;
  fit.estimation_samples = estimation;
  fit.estimation_record = {record.name,
                           {record.input.begin(), record.input.begin() + static_cast<std::ptrdiff_t>(estimation)},
                           {record.output.begin(), record.output.begin() + static_cast<std::ptrdiff_t>(estimation)},
                           record.ts_s, std::nullopt};
  const ResponseRecord& part = fit.estimation_record;
  if (options.model.starts_with("arx")) {
    Expected<ArxModel> arx = FitArx(part.u, part.y, *ArxOrdersFromString(options.model), options.offset);
    if (!arx) return std::unexpected(Error{arx.error().kind, record.name + ": " + arx.error().message});
    fit.arx = std::move(*arx);
  } else {
    ProcessFitOptions process_options;
    process_options.offset = options.offset;
    Expected<ProcessFit> process = FitProcessModel(part, *ProcessModelSpecFromString(options.model), process_options);
    if (!process) return std::unexpected(process.error());
    fit.process = std::move(*process);
  }
  fit.estimation_simulated = Simulate(fit, part.u, part.y, part.ts_s);
  fit.estimation = EvaluateFit(part.y, fit.estimation_simulated);

  if (validation) {
    const std::vector<double> simulated = Simulate(fit, validation->input, validation->output, validation->ts_s);
    fit.validation = EvaluateFit(validation->output, simulated);
    fit.validation_source = validation->name;
    fit.validation_samples = validation->output.size();
    fit.validation_record = ResponseRecord{validation->name, validation->input, validation->output, validation->ts_s, std::nullopt};
    fit.validation_simulated = simulated;
  } else if (options.split) {
    const std::vector<double> simulated = Simulate(fit, record.input, record.output, record.ts_s);
    const std::vector<double> measured = Tail(record.output, estimation);
    fit.validation_simulated = Tail(simulated, estimation);
    fit.validation = EvaluateFit(measured, fit.validation_simulated);
    fit.validation_source = "split " + std::to_string(*options.split).substr(0, 4) + " of " + record.name + " (samples " +
                            std::to_string(estimation) + ".." + std::to_string(n - 1) + ", 0-based)";
    fit.validation_samples = n - estimation;
    fit.validation_record = ResponseRecord{record.name, Tail(record.input, estimation), measured, record.ts_s, std::nullopt};
  }
  return fit;
}

}  // namespace valvemap

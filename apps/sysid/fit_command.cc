#include "sysid/fit_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "frf/model_figures.h"
#include "stage/fit_figures.h"
#include "stage/input_output_fit.h"
#include "stage/stage_documents.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kFitTool = "sysid fit";

// One line per record: file, samples, period, offset, fit % and RMS.
void RecordLines(std::ostream& table, const std::vector<RecordFit>& records, const std::string& unit) {
  for (const RecordFit& record : records) {
    table << "    " << record.record.name << ": " << record.record.y.size() << " samples, Ts "
          << WithUnit(record.record.ts_s, "s", 5);
    if (record.offset) table << ", offset " << WithUnit(*record.offset, unit, 5);
    table << ", fit " << WithUnit(record.quality.fit_pct, "%", 4) << ", RMS " << WithUnit(record.quality.rms, unit, 4)
          << "\n";
  }
}

std::string Table(const InputOutputFit& fit, const FitCommandOptions& options, const StageRecord& record) {
  std::ostringstream table;
  const std::string& unit = record.output_unit;
  const std::size_t more = fit.estimation_records.size() - 1;
  table << kFitTool << ": " << record.name << (more > 0 ? " and " + std::to_string(more) + " more" : "") << ", "
        << options.input << " -> " << options.output << ", model " << options.model << ", Ts "
        << WithUnit(record.ts_s, "s", 5) << "\n";
  if (fit.process) {
    std::vector<std::string> names = fit.process->model.spec.ParameterNames();
    for (std::size_t run = 1; run < fit.estimation_records.size(); ++run) names.push_back(OffsetName(run));
    for (std::size_t i = 0; i < names.size(); ++i) {
      table << "  " << names[i] << " = " << sysid::ParameterWithInterval(fit.process->fit, i, "") << "\n";
    }
    table << sysid::UncertaintyLine(fit.process->fit);
    table << "  poles:";
    for (const auto& p : fit.process->model.ToTransferFunction().Poles()) {
      table << " " << WithUnit(p.real(), "", 5)
            << (p.imag() != 0.0 ? (p.imag() > 0 ? "+" : "") + WithUnit(p.imag(), "", 5) + "j" : "");
    }
    table << " rad/s\n";
    for (const DerivedFigure& figure : ProcessModelFigures(*fit.process, record.ts_s)) {
      table << "  " << figure.label << " = " << WithUnit(figure.value, figure.unit, 5);
      if (figure.half_width_95) {
        table << " (95 % CI " << WithUnit(figure.value - *figure.half_width_95, "", 5) << " .. "
              << WithUnit(figure.value + *figure.half_width_95, figure.unit, 5) << ", delta method)";
      }
      table << "\n";
    }
  } else {
    const ArxModel& arx = *fit.arx;
    table << "  A(q) = 1";
    for (std::size_t i = 0; i < arx.a.size(); ++i)
      table << " " << (arx.a[i] < 0 ? "- " : "+ ") << WithUnit(std::abs(arx.a[i]), "", 5) << " q^-" << i + 1;
    table << "\n  B(q) q^-" << arx.orders.nk << ", B(q) =";
    for (std::size_t i = 0; i < arx.b.size(); ++i)
      table << " " << (arx.b[i] < 0 ? "- " : "+ ") << WithUnit(std::abs(arx.b[i]), "", 5) << " q^-" << i;
    table << "\n  constant = " << WithUnit(arx.constant, unit, 5) << ", one-step prediction RMS (estimation) "
          << WithUnit(arx.one_step_rms, unit, 4) << "\n";
  }
  table << "  estimation (" << fit.estimation_samples << " samples): fit " << WithUnit(fit.estimation.fit_pct, "%", 4)
        << ", RMS " << WithUnit(fit.estimation.rms, unit, 4) << "\n";
  if (fit.estimation_records.size() > 1) RecordLines(table, fit.estimation_records, unit);
  if (fit.validation) {
    table << "  validation, " << fit.validation_source << ": fit " << WithUnit(fit.validation->fit_pct, "%", 4)
          << ", RMS " << WithUnit(fit.validation->rms, unit, 4) << "\n";
    if (fit.validation_records.size() > 1) RecordLines(table, fit.validation_records, unit);
  }
  const auto lags = [](const Correlogram& c, const char* clean) {
    if (c.failing_lags.empty()) return std::string(clean);
    std::string text = "outside at lag";
    text += c.failing_lags.size() > 1 ? "s" : "";
    for (std::size_t i = 0; i < c.failing_lags.size(); ++i)
      text += (i == 0 ? " " : ", ") + std::to_string(c.failing_lags[i]);
    return text;
  };
  table << "  residuals (estimation, 99 % band +-" << WithUnit(fit.residuals.whiteness.bound_99, "", 3)
        << "): autocorrelation, lags 1..25 samples: " << lags(fit.residuals.whiteness, "white")
        << "; input cross-correlation, lags -25..25: " << lags(fit.residuals.cross_correlation, "none outside") << "\n";
  table << "  fit % = 100 (1 - NRMSE) of the simulated response, not one-step prediction\n";
  return table.str();
}

}  // namespace

int RunFit(const FitCommandOptions& options, std::ostream& out) {
  InputOutputFitOptions fit_options{options.model, options.split, !options.no_offset};
  if (Expected<void> valid = fit_options.Validate(); !valid) return cli::ReportError(kFitTool, valid.error());
  if (options.split && !options.validate.empty()) {
    return cli::ReportError(kFitTool, {Error::Kind::kUsage, "give --split or --validate, not both"});
  }
  if (options.ts_s && !(*options.ts_s > 0.0))
    return cli::ReportError(kFitTool, {Error::Kind::kUsage, "--ts must be positive"});
  std::vector<std::string> files = options.files;
  files.insert(files.end(), options.validate.begin(), options.validate.end());
  const RecordColumns columns{options.input, options.output, options.ts_s.value_or(1.0)};
  Expected<std::vector<StageRecord>> records =
      sysid::ReadStageRecords(kFitTool, files, options.ingest, columns, std::cerr);
  if (!records) return cli::ReportError(kFitTool, records.error());
  for (const StageRecord& record : *records) {
    if (!options.ts_s && !record.ts_from_time_column) {
      std::cerr << kFitTool << ": warning: " << record.name
                << " has no time column: the sample period is --ts, default 1 s (one sample)\n";
    }
  }
  const auto fitted = records->begin() + static_cast<std::ptrdiff_t>(options.files.size());
  Expected<InputOutputFit> fit = FitInputOutput({records->begin(), fitted}, {fitted, records->end()}, fit_options);
  if (!fit) return cli::ReportError(kFitTool, fit.error());
  // As the step fits: a parameter the data do not determine is never printed as a result.
  if (fit->process) {
    if (const std::optional<Error> undetermined = sysid::Undetermined(fit->process->fit)) {
      return cli::ReportError(kFitTool, *undetermined);
    }
  }

  if (!options.plot_dir.empty()) {
    std::vector<ResponseRecord> shown;
    std::vector<std::vector<double>> simulated, bands;
    for (const RecordFit& record : fit->estimation_records) {
      shown.push_back(record.record);
      simulated.push_back(record.simulated);
      bands.push_back(record.half_width_95);
    }
    for (const RecordFit& record : fit->validation_records) {
      shown.push_back(record.record);
      shown.back().name = std::filesystem::path(shown.back().name).stem().string() + "-validation";
      simulated.push_back(record.simulated);
      bands.push_back(record.half_width_95);
    }
    Expected<std::vector<std::string>> paths = WriteFitFigures(
        options.plot_dir, "fit", shown, simulated, {options.output, records->front().output_unit, 1.0}, bands);
    if (!paths) return cli::ReportError(kFitTool, paths.error());
    if (Expected<std::string> residuals = WriteResidualFigure(options.plot_dir, "fit", fit->residuals); !residuals) {
      return cli::ReportError(kFitTool, residuals.error());
    }
  }
  const nlohmann::json provenance_options{{"input", options.input},
                                          {"output", options.output},
                                          {"model", options.model},
                                          {"ts_s", records->front().ts_s},
                                          {"split", options.split ? nlohmann::json(*options.split) : nlohmann::json()},
                                          {"offset", !options.no_offset},
                                          {"min_fit_pct", options.min_fit_pct},
                                          {"ingest", options.ingest.ToJson()}};
  nlohmann::ordered_json body = InputOutputBody(*fit, fit_options, records->front().ts_s);
  body["input"] = options.input;
  body["output"] = options.output;
  if (fit->process) body["derived"] = DerivedFiguresJson(ProcessModelFigures(*fit->process, records->front().ts_s));
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("process-model", kFitTool, files, provenance_options, body);
  if (!document) return cli::ReportError(kFitTool, document.error());
  const double judged = fit->validation ? fit->validation->fit_pct : fit->estimation.fit_pct;
  const bool converged = !fit->process || fit->process->fit.summary.IsSolutionUsable();
  return sysid::DeliverChecked(kFitTool, options.output_options, *document, Table(*fit, options, records->front()), out,
                               judged, options.min_fit_pct, converged);
}

cli::Runner SetupFitCommand(CLI::App& tool) {
  auto options = std::make_shared<FitCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "fit", "Process model (p1d, p2ud, ...) or ARX for any input/output record; simulation fit on validation data");
  command
      ->add_option("file", options->files,
                   "Recordings (CSV, MAT or HDF5); several: shared dynamics, an output offset per record, "
                   "each on its own time base")
      ->required();
  command->add_option("--input", options->input, "Input column (header name or role, e.g. u, v)")->required();
  command->add_option("--output", options->output, "Output column (header name or role, e.g. p, x)")->required();
  command
      ->add_option("--model", options->model,
                   "p1, p2, p3 with optional u (underdamped pair), z (zero), d (dead time), e.g. p1d, p2ud; "
                   "or arx:na,nb,nk")
      ->capture_default_str();
  command->add_option("--ts", options->ts_s, "Sample period [s] when the record has no time column (default 1)");
  command->add_option("--split", options->split, "Fraction of the record used for estimation (rest: validation)");
  command->add_option("--validate", options->validate,
                      "Separate validation recordings; each simulated from its own start with its own offset "
                      "(the least-squares constant, dynamics held)");
  command->add_flag("--no-offset", options->no_offset, "No output offset / ARX constant term");
  command->add_option("--min-fit", options->min_fit_pct, "Failed check (exit 1) below this fit % [%]")
      ->capture_default_str();
  command->add_option("--plot", options->plot_dir,
                      "Write measured vs model figures and the residual analysis (PNG) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunFit(*options, std::cout); };
}

}  // namespace valvemap

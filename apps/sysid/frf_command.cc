#include "sysid/frf_command.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kFrfTool = "sysid frf";

std::string Crossing(const CrossingFrequency& c, bool with_error) {
  if (!c.found) return "not crossed between reliable points";
  return WithUnit(c.f_hz, "Hz", 4) + (with_error ? " +- " + WithUnit(c.se_hz, "Hz", 2) + " (1 sigma)" : "");
}

std::string Table(const FrfAnalysis& a, const FrfCommandOptions& options, const StageRecord& record) {
  const FrequencyResponseEstimate& e = a.estimate;
  std::ostringstream table;
  table << kFrfTool << ": " << record.name
        << (options.files.size() > 1 ? " and " + std::to_string(options.files.size() - 1) + " more" : "") << ", "
        << options.input << " -> " << options.output << ", Ts " << WithUnit(e.ts_s, "s", 5) << "\n";
  table << "  H1 by Welch: Hann window, " << e.segment_samples << " samples per segment ("
        << WithUnit(e.resolution_hz, "Hz", 4) << " resolution), overlap " << WithUnit(100.0 * e.overlap, "%", 3) << ", "
        << e.segments << " segments\n";
  table << "  excitation band " << WithUnit(e.band_low_hz, "", 4) << " .. " << WithUnit(e.band_high_hz, "Hz", 4) << "; "
        << e.reliable_points() << " of " << e.points.size()
        << " points reliable (coherence >= " << WithUnit(options.analysis.welch.min_coherence, "", 3) << ")\n";
  double lowest = 1.0, sum = 0.0;
  std::size_t excited = 0;
  for (const FrequencyPoint& p : e.points) {
    if (!p.excited) continue;
    lowest = std::min(lowest, p.coherence), sum += p.coherence, ++excited;
  }
  if (excited > 0) {
    table << "  coherence in the band: mean " << WithUnit(sum / static_cast<double>(excited), "", 3) << ", lowest "
          << WithUnit(lowest, "", 3) << "\n";
  }
  const std::string fit_name = a.fit ? "fit " + a.fit->model.spec.ToString() : "(no fit)";
  table << "                 estimate                          " << fit_name
        << (a.time_domain ? "        time-domain model" : "") << "\n";
  const auto row = [&](const char* name, const CrossingFrequency& estimate, const CrossingFrequency& fit,
                       const std::optional<CrossingFrequency>& model) {
    std::string text = Crossing(estimate, true);
    text.resize(std::max<std::size_t>(text.size() + 2, 34), ' ');
    std::string fitted = a.fit ? Crossing(fit, false) : "-";
    fitted.resize(std::max<std::size_t>(fitted.size() + 2, 18), ' ');
    table << "  " << name << text << fitted << (model ? Crossing(*model, false) : "") << "\n";
  };
  row("-3 dB        ", a.crossings.bandwidth_3db, a.fit_crossings.bandwidth_3db,
      a.time_domain_crossings ? std::optional(a.time_domain_crossings->bandwidth_3db) : std::nullopt);
  row("-90 deg      ", a.crossings.phase_90, a.fit_crossings.phase_90,
      a.time_domain_crossings ? std::optional(a.time_domain_crossings->phase_90) : std::nullopt);
  if (a.fit) {
    const std::vector<std::string> names = a.fit->model.spec.ParameterNames();
    table << "  " << fit_name << ":";
    for (std::size_t i = 0; i + 1 < names.size(); ++i)
      table << " " << names[i] << " = " << WithUnit(a.fit->model.parameters[i], "", 5);
    table << "\n  fit " << WithUnit(a.fit->fit_pct, "%", 4) << " (frequency domain, reliable points)"
          << (a.fit->summary.IsSolutionUsable() ? "" : "; the solver did not converge") << "\n";
  } else {
    table << "  " << a.fit_note << "\n";
  }
  if (a.time_domain)
    table << "  time-domain model: " << a.time_domain->source << " (" << a.time_domain->schema << ")\n";
  table << "  output rate: peak " << WithUnit(a.rate_limit.peak_rate, record.output_unit + "/s", 4) << ", "
        << WithUnit(100.0 * a.rate_limit.fraction_at_peak, "%", 3) << " of samples near it"
        << (a.rate_limit.rate_limited ? ": RATE-LIMITED (large-signal response)" : "") << "\n";
  return table.str();
}

}  // namespace

int RunFrf(const FrfCommandOptions& options, std::ostream& out) {
  FrfOptions analysis_options = options.analysis;
  if (!options.band_hz.empty()) {
    if (options.band_hz.size() != 2)
      return cli::ReportError(kFrfTool, {Error::Kind::kUsage, "--band-hz takes LOW,HIGH"});
    analysis_options.welch.band_low_hz = options.band_hz[0];
    analysis_options.welch.band_high_hz = options.band_hz[1];
  }
  if (Expected<void> valid = analysis_options.welch.Validate(); !valid)
    return cli::ReportError(kFrfTool, valid.error());
  if (Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(analysis_options.model); !spec) {
    return cli::ReportError(kFrfTool, spec.error());
  }
  if (options.ts_s && !(*options.ts_s > 0.0))
    return cli::ReportError(kFrfTool, {Error::Kind::kUsage, "--ts must be positive"});
  std::optional<TimeDomainModel> time_domain;
  if (!options.model_document.empty()) {
    Expected<TimeDomainModel> model = ReadTimeDomainModel(options.model_document);
    if (!model) return cli::ReportError(kFrfTool, model.error());
    time_domain = std::move(*model);
  }
  const RecordColumns columns{options.input, options.output, options.ts_s.value_or(1.0)};
  Expected<std::vector<StageRecord>> records =
      sysid::ReadStageRecords(kFrfTool, options.files, options.ingest, columns, std::cerr);
  if (!records) return cli::ReportError(kFrfTool, records.error());
  const double ts_s = records->front().ts_s;
  std::vector<IoRecord> pairs;
  for (const StageRecord& record : *records) {
    if (!options.ts_s && !record.ts_from_time_column) {
      std::cerr << kFrfTool << ": warning: " << record.name
                << " has no time column: the sample period is --ts, default 1 s (frequencies in cycles per sample)\n";
    }
    if (std::abs(record.ts_s - ts_s) > 1e-9 * ts_s) {
      return cli::ReportError(
          kFrfTool, {Error::Kind::kBadInput, record.name + ": sample period " + WithUnit(record.ts_s, "s", 5) +
                                                 " differs from " + records->front().name + "'s " +
                                                 WithUnit(ts_s, "s", 5) + " (the spectra are averaged together)"});
    }
    pairs.push_back({record.name, record.input, record.output});
  }
  Expected<FrfAnalysis> analysis = AnalyseFrequencyResponse(pairs, ts_s, analysis_options, time_domain);
  if (!analysis) return cli::ReportError(kFrfTool, analysis.error());
  if (analysis->rate_limit.rate_limited) {
    std::cerr << kFrfTool << ": warning: the output is rate-limited ("
              << WithUnit(100.0 * analysis->rate_limit.fraction_at_peak, "%", 3) << " of samples at its peak rate "
              << WithUnit(analysis->rate_limit.peak_rate, records->front().output_unit + "/s", 4)
              << "): the -3 dB and -90 deg figures are large-signal, not the linear response\n";
  }
  const FrfLabels labels{options.input, options.output, records->front().input_unit, records->front().output_unit};
  if (!options.plot_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.plot_dir, error);
    if (error)
      return cli::ReportError(
          kFrfTool, {Error::Kind::kBadInput, "cannot create directory " + options.plot_dir + ": " + error.message()});
    const std::string path = (std::filesystem::path(options.plot_dir) / "frf-bode.png").string();
    if (Expected<void> written = WriteBodeFigure(*analysis, labels, path); !written)
      return cli::ReportError(kFrfTool, written.error());
  }
  const nlohmann::json provenance_options{
      {"input", options.input},
      {"output", options.output},
      {"fit", analysis_options.model},
      {"model", options.model_document.empty() ? nlohmann::json() : nlohmann::json(options.model_document)},
      {"ts_s", ts_s},
      {"segment_samples", analysis_options.welch.segment_samples},
      {"overlap", analysis_options.welch.overlap},
      {"points_per_decade", analysis_options.welch.points_per_decade},
      {"min_coherence", analysis_options.welch.min_coherence},
      {"band_hz", {analysis_options.welch.band_low_hz, analysis_options.welch.band_high_hz}},
      {"ingest", options.ingest.ToJson()}};
  std::vector<std::string> inputs = options.files;
  if (!options.model_document.empty()) inputs.push_back(options.model_document);
  Expected<nlohmann::ordered_json> document = sysid::MakeDocument(
      "frf", kFrfTool, inputs, provenance_options, FrfBody(*analysis, analysis_options, labels, records->size()));
  if (!document) return cli::ReportError(kFrfTool, document.error());
  return cli::Deliver(kFrfTool, options.output_options, *document, Table(*analysis, options, records->front()), out);
}

cli::Runner SetupFrfCommand(CLI::App& tool) {
  auto options = std::make_shared<FrfCommandOptions>();
  CLI::App* command = tool.add_subcommand(
      "frf", "Frequency response (H1, Welch) with coherence, -3 dB and -90 deg frequencies and a fitted process model");
  command
      ->add_option("file", options->files,
                   "Recordings (CSV, MAT or HDF5), same sample period; their spectra are averaged")
      ->required();
  command->add_option("--input", options->input, "Input column (header name or role, e.g. v, u)")->required();
  command->add_option("--output", options->output, "Output column (header name or role, e.g. x, p)")->required();
  command
      ->add_option("--fit", options->analysis.model,
                   "Process model fitted to the estimate, as sysid fit --model names them: p1, p2, p3 with optional "
                   "u, z, d (e.g. p2ud)")
      ->capture_default_str();
  command->add_option(
      "--model", options->model_document,
      "Time-domain model document to compare (sysid fit process-model, sysid step primary-stage or main-stage)");
  command->add_option("--ts", options->ts_s, "Sample period [s] when the record has no time column (default 1)");
  command
      ->add_option("--segment", options->analysis.welch.segment_samples,
                   "Welch segment length [samples]; 0: the largest power of two giving >= 8 segments")
      ->capture_default_str();
  command->add_option("--overlap", options->analysis.welch.overlap, "Overlap of consecutive segments [fraction]")
      ->capture_default_str();
  command->add_option("--points-per-decade", options->analysis.welch.points_per_decade, "Log frequency grid density")
      ->capture_default_str();
  command
      ->add_option("--min-coherence", options->analysis.welch.min_coherence,
                   "Points below this coherence are unreliable")
      ->capture_default_str();
  command
      ->add_option("--band-hz", options->band_hz,
                   "Excitation band LOW,HIGH [Hz]; points outside are unreliable (default: from the input's spectrum)")
      ->delimiter(',');
  command->add_option("--plot", options->plot_dir, "Write the Bode figure (frf-bode.png) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunFrf(*options, std::cout); };
}

}  // namespace valvemap

#include "sysid/static_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "plot/plot.h"
#include "stage/primary_static_fit.h"
#include "stage/stage_documents.h"
#include "stage/stage_report.h"
#include "sysid/commands.h"
#include "sysid/sysid_common.h"

namespace valvemap {
namespace {

constexpr const char* kStaticTool = "sysid static";

// dP against command per supply pressure: the held levels and the fitted lines.
Expected<void> PlotLevels(const std::string& directory, const PrimaryStaticFit& fit) {
  plot::Chart chart;
  chart.title = "Primary stage staircase: steady dP per held command";
  chart.x_axis = {"command V", "V"};
  chart.y_axis = {"primary-stage dP", "MPa", 1e-6};
  for (std::size_t r = 0; r < fit.runs.size(); ++r) {
    const StaticRun& run = fit.runs[r];
    plot::Series levels{.label = "Ps " + WithUnit(run.supply_Pa * 1e-6, "MPa", 3),
                        .color = plot::SeriesColor(static_cast<int>(r)),
                        .style = plot::SeriesStyle::kMarkers};
    plot::Series line{.color = plot::SeriesColor(static_cast<int>(r))};
    for (const StaticLevel& level : run.levels) {
      levels.x.push_back(level.voltage_V);
      levels.y.push_back(level.dp_Pa);
      line.x.push_back(level.voltage_V);
      line.y.push_back(run.bias_Pa + fit.model.GainAt(run.supply_Pa) * level.voltage_V);
    }
    chart.series.push_back(levels);
    chart.series.push_back(line);
  }
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return BadInput("cannot create the figure folder " + directory + ": " + error.message());
  return plot::WriteChartPng(chart, (std::filesystem::path(directory) / "primary-static.png").string());
}

}  // namespace

int RunStatic(const StaticCommandOptions& options, std::ostream& out) {
  if (options.stage != "primary") {
    return cli::ReportError(kStaticTool, {Error::Kind::kUsage, "--stage " + options.stage +
                                                                   ": static tests exist for the primary stage only"});
  }
  if (options.files.empty())
    return cli::ReportError(kStaticTool, {Error::Kind::kUsage, "no staircase recordings given"});
  PrimaryStaticOptions fit_options;
  fit_options.settled_fraction = options.settled_fraction;
  fit_options.saturation_tolerance = options.saturation_tolerance;
  if (Expected<void> valid = fit_options.Validate(); !valid) return cli::ReportError(kStaticTool, valid.error());
  const RecordColumns columns{options.input, options.output, std::nullopt};
  Expected<std::vector<StageRecord>> staircases =
      sysid::ReadStageRecords(kStaticTool, options.files, options.ingest, columns, std::cerr);
  if (!staircases) return cli::ReportError(kStaticTool, staircases.error());
  Expected<std::vector<StageRecord>> ramps =
      sysid::ReadStageRecords(kStaticTool, options.ramps, options.ingest, columns, std::cerr);
  if (!ramps) return cli::ReportError(kStaticTool, ramps.error());
  Expected<PrimaryStaticFit> fit = FitPrimaryStatic(*staircases, *ramps, fit_options);
  if (!fit) return cli::ReportError(kStaticTool, fit.error());
  if (!options.plot_dir.empty()) {
    if (Expected<void> plotted = PlotLevels(options.plot_dir, *fit); !plotted)
      return cli::ReportError(kStaticTool, plotted.error());
  }

  const std::string table = stage::PrimaryStaticTable(kStaticTool, *fit);

  std::vector<std::string> inputs = options.files;
  inputs.insert(inputs.end(), options.ramps.begin(), options.ramps.end());
  const nlohmann::json provenance_options{{"stage", options.stage},
                                          {"input", options.input},
                                          {"output", options.output},
                                          {"ramps", options.ramps},
                                          {"settled_fraction", options.settled_fraction},
                                          {"saturation_tolerance", options.saturation_tolerance},
                                          {"min_r2", options.min_r_squared},
                                          {"ingest", options.ingest.ToJson()}};
  Expected<nlohmann::ordered_json> document =
      sysid::MakeDocument("primary-stage", kStaticTool, inputs, provenance_options, PrimaryStaticBody(*fit));
  if (!document) return cli::ReportError(kStaticTool, document.error());
  if (const int code = cli::Deliver(kStaticTool, options.output_options, *document, table, out); code != 0) return code;
  const GainLaw& law = fit->gain_law;
  if (law.separable && law.r_squared < options.min_r_squared) {  // one setting: no line, no R^2
    return cli::ReportError(
        kStaticTool, {Error::Kind::kCheckFailed, "check failed: gain law R^2 " + WithUnit(law.r_squared, "", 4) +
                                                     " is below --min-r2 " + WithUnit(options.min_r_squared, "", 4)});
  }
  return 0;
}

cli::Runner SetupStaticCommand(CLI::App& tool) {
  auto options = std::make_shared<StaticCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("static", "Primary-stage gain law from staircase tests (eq 2.17), hysteresis from ramps");
  command->add_option("files", options->files,
                      "Staircase recordings (CSV, MAT or HDF5), at two or more supply pressures");
  command
      ->add_option("--ramp", options->ramps,
                   "Ramp recordings for the hysteresis and, past the linear range, the command saturation. Repeatable")
      ->allow_extra_args(false);
  command->add_option("--stage", options->stage, "primary")->capture_default_str();
  command->add_option("--input", options->input, "Command column")->capture_default_str();
  command->add_option("--output", options->output, "Primary-stage dP column")->capture_default_str();
  command->add_option("--settled-fraction", options->settled_fraction, "Last part of each level averaged")
      ->capture_default_str();
  command
      ->add_option("--saturation-tolerance", options->saturation_tolerance,
                   "Relative shortfall from the line that marks saturation")
      ->capture_default_str();
  command->add_option("--min-r2", options->min_r_squared, "Failed check (exit 1) when the gain law's R^2 is below this")
      ->capture_default_str();
  command->add_option("--plot", options->plot_dir, "Write the levels and lines (PNG) to this folder");
  cli::AddIngestOptions(*command, options->ingest);
  sysid::AddDocumentOptions(*command, options->output_options);
  return [options] { return RunStatic(*options, std::cout); };
}

}  // namespace valvemap

#include "valvemap/datasheet_command.h"

#include <iostream>
#include <memory>

#include "base/provenance.h"
#include "datasheet/datasheet_figure.h"
#include "datasheet/datasheet_report.h"
#include "datasheet/valve_datasheet.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kDatasheetTool = "valvemap datasheet";

nlohmann::json OptionsJson(const DatasheetCommandOptions& command) {
  nlohmann::json options = {{"rated_drop_MPa", command.rated_drop_MPa}, {"ingest", command.ingest.ToJson()}};
  if (command.rated_command_V) options["rated_command_V"] = *command.rated_command_V;
  if (!command.frf_path.empty()) options["frf"] = command.frf_path;
  return options;
}

}  // namespace

int RunDatasheet(const DatasheetCommandOptions& command, std::ostream& out) {
  Expected<ReadOptions> read = command.ingest.ToReadOptions();
  if (!read) return cli::ReportError(kDatasheetTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kDatasheetTool, command.runs, *read, std::cerr);
  if (!recordings) return cli::ReportError(kDatasheetTool, recordings.error());
  datasheet::DatasheetRecords records;
  for (const Recording& recording : *recordings) {
    if (Expected<void> assigned = datasheet::AssignRecord(recording, records); !assigned) {
      return cli::ReportError(kDatasheetTool, assigned.error());
    }
  }
  datasheet::DatasheetOptions options;
  options.rated_drop_Pa = command.rated_drop_MPa * 1e6;
  options.rated_command_V = command.rated_command_V;
  Expected<datasheet::Datasheet> sheet = datasheet::ComputeDatasheet(records, options);
  if (!sheet) return cli::ReportError(kDatasheetTool, sheet.error());
  std::vector<std::string> inputs = command.runs;
  if (!command.frf_path.empty()) {
    Expected<datasheet::FrequencyFigures> frequency = datasheet::ReadFrequencyFigures(command.frf_path);
    if (!frequency) return cli::ReportError(kDatasheetTool, frequency.error());
    sheet->frequency = *frequency;
    inputs.push_back(command.frf_path);
  }
  Expected<nlohmann::json> provenance = MakeProvenance(kDatasheetTool, inputs, OptionsJson(command));
  if (!provenance) return cli::ReportError(kDatasheetTool, provenance.error());
  nlohmann::ordered_json document = datasheet::DatasheetToJson(*sheet);
  document["provenance"] = *provenance;
  if (!command.plot_path.empty()) {
    if (Expected<void> written = datasheet::WriteDatasheetFigure(*sheet, command.plot_path); !written) {
      return cli::ReportError(kDatasheetTool, written.error());
    }
  }
  return cli::Deliver(kDatasheetTool, command.output, document, datasheet::DatasheetTable(*sheet), out);
}

cli::Runner SetupDatasheetCommand(CLI::App& tool) {
  auto options = std::make_shared<DatasheetCommandOptions>();
  CLI::App* command =
      tool.add_subcommand("datasheet",
                          "Valve datasheet (ISO 10770-1): rated flow, flow gain, linearity, symmetry, hysteresis, "
                          "threshold, overlap, pressure gain, internal leakage, from valvesim's valve tests");
  command
      ->add_option("RUN", options->runs,
                   "Valve-test recordings, each with a '# procedure: flow-triangle | pressure-gain | "
                   "internal-leakage' line")
      ->required();
  command->add_option("--frf", options->frf_path,
                      "valvemap/frf/1 document (sysid frf): its -3 dB and -90 deg frequencies");
  command->add_option("--rated-drop-MPa", options->rated_drop_MPa, "Valve pressure drop the flows are stated at [MPa]")
      ->capture_default_str();
  command->add_option("--rated-command-V", options->rated_command_V,
                      "Rated command [V] (default: the flow test's largest command)");
  command->add_option("--plot", options->plot_path, "One-page PNG of the curves");
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunDatasheet(*options, std::cout); };
}

}  // namespace valvemap

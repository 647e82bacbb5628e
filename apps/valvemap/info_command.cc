#include "valvemap/info_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "base/json_document.h"
#include "base/provenance.h"
#include "log/recording_summary.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

constexpr const char* kInfoTool = "valvemap info";

// A number for people: 6 significant digits, then its unit.
std::string WithUnit(double value, std::string_view unit) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return unit.empty() || unit == "1" ? std::string(text) : std::string(text) + " " + std::string(unit);
}

// Characters, not bytes, so "°C" pads like "mm".
std::size_t DisplayWidth(std::string_view text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// Rows of cells, each column padded to its widest cell plus two spaces, indented by two.
std::string AlignedTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], DisplayWidth(row[c]));
  }
  std::string table;
  for (const auto& row : rows) {
    table += "  ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      table += row[c];
      if (c + 1 < row.size()) table += std::string(widths[c] - DisplayWidth(row[c]) + 2, ' ');
    }
    table += "\n";
  }
  return table;
}

std::string_view RoleName(const Column& column) { return column.role ? ToString(*column.role) : std::string_view("-"); }

nlohmann::ordered_json FileDocument(const Recording& r, const RecordingSummary& s) {
  nlohmann::ordered_json file;
  file["file"] = r.source;
  file["rows"] = s.rows;
  file["dropped_rows"] = s.dropped_rows;
  if (s.duration_s) file["duration_s"] = *s.duration_s;
  if (s.sample_rate_hz) file["sample_rate_hz"] = *s.sample_rate_hz;
  file["metadata"] = nlohmann::ordered_json::array();
  for (const MetadataEntry& entry : r.metadata) {
    nlohmann::ordered_json item{{"key", entry.key}, {"raw_key", entry.raw_key}, {"text", entry.text}};
    if (entry.value) {
      item["value_si"] = *entry.value;
      item["si_unit"] = entry.unit ? SiUnitName(entry.unit->quantity) : SiUnitName(Quantity::kDimensionless);
    }
    file["metadata"].push_back(std::move(item));
  }
  file["comments"] = r.comments;
  file["columns"] = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    const Column& column = r.columns[c];
    nlohmann::ordered_json item;
    item["header"] = column.header;
    if (!column.variable.empty()) item["variable"] = column.variable;
    item["role"] = column.role ? nlohmann::ordered_json(ToString(*column.role)) : nlohmann::ordered_json();
    item["role_from"] = column.role_match;
    item["unit"] = column.unit_text;
    item["unit_used"] = column.unit.symbol;
    item["si_unit"] = SiUnitName(column.unit.quantity);
    item["min_si"] = s.columns[c].min;
    item["max_si"] = s.columns[c].max;
    item["mean_si"] = s.columns[c].mean;
    file["columns"].push_back(std::move(item));
  }
  return file;
}

std::string FileTable(const Recording& r, const RecordingSummary& s) {
  std::ostringstream table;
  table << r.source << "\n";
  table << "  rows         " << s.rows << " (" << s.dropped_rows << " dropped)\n";
  if (s.duration_s) {
    const std::span<const double> t = r.Values(Role::kTime);
    table << "  time         " << WithUnit(t.front(), "s") << " to " << WithUnit(t.back(), "s") << " ("
          << WithUnit(*s.duration_s, "s") << ")";
    if (s.sample_rate_hz) table << ", sample rate " << WithUnit(*s.sample_rate_hz, "Hz");
    table << "\n";
  } else {
    table << "  time         no time column\n";
  }
  for (const std::string& comment : r.comments) table << "  # " << comment << "\n";
  for (const MetadataEntry& entry : r.metadata) {
    table << "  # " << entry.raw_key << ": " << entry.text;
    if (entry.unit) table << "  (= " << WithUnit(*entry.value, SiUnitName(entry.unit->quantity)) << ")";
    table << "\n";
  }
  // MAT and HDF5 files: which variable each column came from, last so the rest reads as for CSV.
  const bool variables =
      std::any_of(r.columns.begin(), r.columns.end(), [](const Column& column) { return !column.variable.empty(); });
  std::vector<std::vector<std::string>> rows = {{"header", "role", "unit", "min", "max", "mean", "role from"}};
  if (variables) rows.front().push_back("variable");
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    const Column& column = r.columns[c];
    const std::string_view si = SiUnitName(column.unit.quantity);
    // The unit as written; in parentheses the one used when it was assumed or overridden.
    std::string unit = column.unit_text;
    if (column.unit.symbol != column.unit_text) unit += (unit.empty() ? "(" : " (") + column.unit.symbol + ")";
    rows.push_back({column.header, std::string(RoleName(column)), unit, WithUnit(s.columns[c].min, si),
                    WithUnit(s.columns[c].max, si), WithUnit(s.columns[c].mean, si),
                    column.role_match.empty() ? "-" : column.role_match});
    if (variables) rows.back().push_back(column.variable.empty() ? "-" : column.variable);
  }
  table << AlignedTable(rows);
  return table.str();
}

}  // namespace

int RunInfo(const InfoOptions& options, std::ostream& out) {
  Expected<ReadOptions> read = options.ingest.ToReadOptions();
  if (!read) return cli::ReportError(kInfoTool, read.error());
  Expected<std::vector<Recording>> recordings = cli::ReadRecordings(kInfoTool, options.files, *read, std::cerr);
  if (!recordings) return cli::ReportError(kInfoTool, recordings.error());
  Expected<nlohmann::json> provenance = MakeProvenance(kInfoTool, options.files, options.ingest.ToJson());
  if (!provenance) return cli::ReportError(kInfoTool, provenance.error());

  nlohmann::ordered_json document;
  document["schema"] = SchemaName("info", 1);
  document["provenance"] = *provenance;
  document["files"] = nlohmann::ordered_json::array();
  std::string table;
  for (const Recording& recording : *recordings) {
    const RecordingSummary summary = Summarize(recording);
    document["files"].push_back(FileDocument(recording, summary));
    if (!table.empty()) table += "\n";
    table += FileTable(recording, summary);
  }
  return cli::Deliver(kInfoTool, options.output, document, table, out);
}

cli::Runner SetupInfoCommand(CLI::App& tool) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command =
      tool.add_subcommand("info", "Show what ingestion makes of recordings: rows, time span, metadata, columns in SI");
  command->add_option("FILE", options->files, "Rig recordings (CSV, MAT or HDF5)")->required();
  cli::AddIngestOptions(*command, options->ingest);
  cli::AddOutputOptions(*command, options->output);
  return [options] { return RunInfo(*options, std::cout); };
}

}  // namespace valvemap

#include "common/ingest_options.h"

#include <ostream>
#include <string>

namespace valvemap::cli {

Expected<ReadOptions> IngestOptions::ToReadOptions(const std::vector<Role>& required_roles) const {
  ReadOptions read;
  Expected<std::map<Role, std::string>> column_overrides = ParseRoleAssignments(columns);
  if (!column_overrides) return UsageError("--column: " + column_overrides.error().message);
  Expected<std::map<Role, std::string>> unit_overrides = ParseRoleAssignments(units);
  if (!unit_overrides) return UsageError("--unit: " + unit_overrides.error().message);
  read.column_overrides = std::move(*column_overrides);
  read.unit_overrides = std::move(*unit_overrides);
  read.required_roles = required_roles;
  read.strict = strict;
  if (Expected<void> valid = read.Validate(); !valid) return std::unexpected(valid.error());
  return read;
}

nlohmann::json IngestOptions::ToJson() const { return {{"column", columns}, {"unit", units}, {"strict", strict}}; }

void AddIngestOptions(CLI::App& command, IngestOptions& options) {
  std::string roles;
  for (const Role role : AllRoles()) roles += (roles.empty() ? "" : " ") + std::string(ToString(role));
  command
      .add_option("--column", options.columns,
                  "ROLE=HEADER: the column that has ROLE (" + roles +
                      "); HEADER as written, with or without its unit. Without it roles come "
                      "from the headers' aliases and words (docs/log-ingestion.md). Repeatable")
      ->allow_extra_args(false);
  command
      .add_option("--unit", options.units,
                  "ROLE=UNIT: the unit ROLE's column is written in, overriding its header. "
                  "Repeatable")
      ->allow_extra_args(false);
  command.add_flag("--strict", options.strict,
                   "Treat a row with an empty or NaN cell as an error instead of dropping it");
}

Expected<std::vector<Recording>> ReadRecordings(const std::string& tool, const std::vector<std::string>& paths,
                                                const ReadOptions& options, std::ostream& warnings) {
  std::vector<Recording> recordings;
  for (const std::string& path : paths) {
    std::vector<std::string> messages;
    Expected<Recording> recording = ReadRecordingFile(path, options, &messages);
    for (const std::string& message : messages) warnings << tool << ": warning: " << message << "\n";
    if (!recording) return std::unexpected(recording.error());
    recordings.push_back(std::move(*recording));
  }
  return recordings;
}

}  // namespace valvemap::cli

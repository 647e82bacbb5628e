// The ingestion flags every subcommand that reads rig recordings offers (valvemap info, fit,
// zone; sysid ...), so they are spelled and behave the same everywhere:
//   --column ROLE=HEADER   which column has ROLE (HEADER as written, with or without its unit)
//   --unit ROLE=UNIT       the unit ROLE's column is in, whatever its header says
//   --strict               a row with an empty or NaN cell is an error, not dropped
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording_reader.h"

namespace valvemap::cli {

struct IngestOptions {
  std::vector<std::string> columns;  // "ROLE=HEADER" as given
  std::vector<std::string> units;    // "ROLE=UNIT" as given
  bool strict = false;

  // The ReadOptions these flags ask for, needing `required_roles`. kUsage error naming the bad
  // flag value (unknown role, malformed, unknown unit or one of the wrong quantity).
  Expected<ReadOptions> ToReadOptions(const std::vector<Role>& required_roles = {}) const;

  // The flags as recorded in a document's provenance options.
  nlohmann::json ToJson() const;
};

void AddIngestOptions(CLI::App& command, IngestOptions& options);

// Reads every file in `paths` with `options` (CSV, MAT or HDF5: log/recording_reader.h); each
// warning is printed on `warnings` as "tool: warning: ...". Stops at the first file that fails (its Error is returned).
Expected<std::vector<Recording>> ReadRecordings(const std::string& tool, const std::vector<std::string>& paths,
                                                const ReadOptions& options, std::ostream& warnings);

}  // namespace valvemap::cli

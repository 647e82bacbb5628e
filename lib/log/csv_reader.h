// Reading rig CSV recordings (issue: Foundation, log ingestion).
//
// Format: optional '#' comment lines, among them "# key: value" metadata; then a header row;
// then data rows. Delimiter ',', ';' or tab, detected from the header. UTF-8, CRLF accepted.
// Units in the header in brackets or parentheses: "spool [mm]", "dP (psi)"; converted to SI
// here. A column with no unit is taken as SI and warned about once. Where dp is absent but p1
// and p2 exist, a dp column (p1 - p2) is appended.
//
// Errors (kBadInput, exit code 3), exact texts pinned by tests:
//   file:line:column: expected a number, got "abc"
//   file:line:column: unknown unit "furlong" (known: ...)
//   file: missing column for role 'q' (needed: x, dp, q; headers found: "t [s]", ...)
//   file:line: time not strictly increasing (t = 0.1 s after 0.1 s)
//   file: empty file (no header row)
//   file:line: expected N cells as in the header, got M
//   file:line:column: ambiguous columns for role 'x': "x [mm]" (column 2), "spool [mm]" (column 3)
// Empty or NaN cells: the row is dropped and counted in a warning; with `strict`, an error.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap {

struct ReadOptions {
  std::map<Role, std::string> column_overrides;  // --column ROLE=HEADER (with or without unit)
  std::map<Role, std::string> unit_overrides;    // --unit ROLE=UNIT
  std::vector<Role> required_roles;              // missing ones are an error
  bool strict = false;                           // empty/NaN cells are an error, not a dropped row

  // Checks the overrides name known units; kUsage error otherwise.
  Expected<void> Validate() const;
};

// Parses "ROLE=VALUE" strings from the command line into `overrides` (kUsage on a bad role).
Expected<std::map<Role, std::string>> ParseRoleAssignments(const std::vector<std::string>& items);

// Reads `path`. Warnings (unit assumed, rows dropped) are appended to `warnings` (the apps print
// them on stderr), one per column or kind.
Expected<Recording> ReadRecording(const std::string& path, const ReadOptions& options,
                                  std::vector<std::string>* warnings);

// The same from text in memory; `source` names it in messages.
Expected<Recording> ParseRecording(std::string_view text, const std::string& source,
                                   const ReadOptions& options, std::vector<std::string>* warnings);

}  // namespace valvemap

// Reading rig CSV recordings (log ingestion, the first pipeline stage).
//
// Format: optional '#' comment lines, among them "# key: value" metadata (recording.h; the unit
// may follow the number, "650 psi" or "650 [psi]", or the key, "supply pressure [psi]: 650");
// then a header row; then data rows. Delimiter ',', ';' or tab: whichever occurs most often in
// the header. UTF-8 (a byte-order mark is skipped), CRLF accepted, blank lines and '#' lines
// among the data skipped, cells and headers may be enclosed in double quotes. Units in the
// header in brackets or parentheses: "spool [mm]", "dP (psi)"; converted to SI here. A column
// with no unit is taken as SI and warned about once. Where dp is absent but p1 and p2 exist, a
// dp column (header "dp = p1 - p2", in Pa) is appended. Roles: --column overrides, else what
// each header names (MatchRoles in log/column_role.h: a whole-header alias, else its words).
//
// Errors, exact texts pinned by lib/log/test/csv_reader_badinput_test.cc. Bad input (exit 3):
//   file:line:column: expected a number, got "abc"
//   file:line:column: unknown unit "furlong" (known: s, ms, ...)
//   file:line:column: column "x [psi]": unit "psi" is a pressure unit; role 'x' needs a length unit
//   file: missing column for role 'q' (needed: x, dp, q; headers found: "t [s]", ...)
//   file:line: time not strictly increasing (t = 0.1 s after 0.1 s)
//   file: empty file (no header row)
//   file: no data rows after the header (line 3)
//   file:line: expected 6 cells as in the header, got 5
//   file:line:column: ambiguous columns for role 'x': "x [mm]" (column 2), "spool [mm]"
//     (column 3); choose one with --column x=HEADER
//   file:line:column: header "Supply pressure A [bar]" names more than one role: 'p1' (words
//     "pressure", "a"), 'ps' (words "supply", "pressure"); choose one with
//     --column p1="Supply pressure A [bar]" or --column ps="Supply pressure A [bar]"
//   file:line:column: empty cell (--strict)       file:line:column: NaN cell (--strict)
// Usage errors (exit 2), from the overrides:
//   file: --column x="foo" matches no header (headers found: ...)
//   --unit x=psi: "psi" is a pressure unit; role 'x' needs a length unit
// Line and column are 1-based; columns count UTF-8 characters.
// Empty or NaN cells: the row is dropped and counted in a warning; with `strict`, an error.
// From 1 MiB of data rows on, the rows are parsed in two halves split at a line boundary, on
// two threads (base/parallel_chunks.h): the same recording, and the same first error in file
// order with the whole file's line number, as one pass.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap {

// The header of the dp column derived from p1 and p2 where the recording has no dp.
inline constexpr std::string_view kDerivedDpHeader = "dp = p1 - p2";

struct ReadOptions {
  std::map<Role, std::string> column_overrides;  // --column ROLE=HEADER (with or without unit)
  std::map<Role, std::string> unit_overrides;    // --unit ROLE=UNIT
  std::vector<Role> required_roles;              // missing ones are an error
  bool strict = false;                           // empty/NaN cells are an error, not a dropped row

  // Checks the unit overrides are known units of their role's quantity; kUsage error otherwise.
  Expected<void> Validate() const;
};

// Parses "ROLE=VALUE" strings from the command line into `overrides` (kUsage on a bad role).
Expected<std::map<Role, std::string>> ParseRoleAssignments(const std::vector<std::string>& items);

// Reads `path` in one go and parses it as ParseRecording does. "cannot open PATH: reason" when
// it cannot be read. Warnings (unit assumed, rows dropped, metadata unit unknown) are appended
// to `warnings` (the apps print them on stderr), one per column or kind.
Expected<Recording> ReadRecording(const std::string& path, const ReadOptions& options,
                                  std::vector<std::string>* warnings);

// The same from text in memory; `source` names it in messages.
Expected<Recording> ParseRecording(std::string_view text, const std::string& source, const ReadOptions& options,
                                   std::vector<std::string>* warnings);

// The steps every reader shares once it has named columns (the MAT and HDF5 readers,
// log/signal_table.h, call them too, so roles, units and metadata mean the same in every format).
//
// Where column `index`'s header was read, or with `at_unit` its unit, as a message prefix:
// "file:line:column" in a CSV file, "file: variable 'q'" in a MAT or HDF5 file.
using HeaderLocation = std::function<std::string(std::size_t index, bool at_unit)>;

// Gives roles to `columns` (their `name` and `header` set): --column overrides first, then
// aliases (column_role.h). Unmatched override: kUsage; two columns for one role: kBadInput at
// the second one's header.
Expected<void> AssignRoles(const std::string& source, const HeaderLocation& where, const ReadOptions& options,
                           std::vector<Column>* columns);

// Sets each column's `unit`: the --unit override, else its `unit_text`, else SI with a warning.
// An unknown unit or one of the wrong quantity for the role: kBadInput at the unit.
Expected<void> AssignUnits(const std::string& source, const HeaderLocation& where, const ReadOptions& options,
                           std::vector<Column>* columns, std::vector<std::string>* warnings);

// A metadata entry from its key and value as written (recording.h: "650 psi", "ps [bar]" and
// "210"); `where` prefixes the warning for a unit it does not know (the value is kept as text).
MetadataEntry ParseMetadata(std::string_view raw_key, std::string_view value_text, const std::string& where,
                            std::vector<std::string>* warnings);

// After the values are in SI: appends dp = p1 - p2 where the rig logged only the port
// pressures, then checks `options.required_roles` ("file: missing column for role 'q' ...").
Expected<void> CompleteRecording(const ReadOptions& options, Recording* recording);

}  // namespace valvemap

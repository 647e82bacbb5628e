// A rig recording after ingestion: columns of samples in SI with their roles, plus metadata.
// Produced by log/recording_reader.h (CSV: log/csv_reader.h; MAT, HDF5: log/signal_table.h); written by
// log/csv_writer.h (valvesim writes this format).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "log/column_role.h"
#include "log/units.h"

namespace valvemap {

struct Column {
  std::string header;           // as written, e.g. "dP (psi)"
  std::string name;             // header without the unit, trimmed: "dP"
  std::string unit_text;        // unit as written ("psi"), empty when none was given
  Unit unit;                    // the parsed unit (SI assumed when none was given)
  std::optional<Role> role;     // role assigned by alias, header words or --column override
  std::vector<double> values;   // samples in SI (degC for temperature)
  std::size_t field = 0;        // 0-based cell index in the data lines (dp = p1 - p2: p1's cell)
  std::string variable;         // MAT/HDF5: where it was read ("log.signals(2).values",
                                // "/run/q"); empty in a CSV recording
  std::string role_match = {};  // how the role was found: RoleMatch::Describe(), "--column", "p1 - p2"
};

// Where a value was read: 1-based line and column (UTF-8 characters) of its number; 0 when
// unknown.
struct SourcePosition {
  long line = 0;
  long column = 0;
};

// "# key: value" lines before the header. Keys are normalised: lower case, runs of spaces,
// '-' and '_' folded to one '_' ("Supply pressure" -> "supply_pressure").
struct MetadataEntry {
  std::string key;              // normalised key
  std::string raw_key;          // as written
  std::string text;             // the value as written ("650 psi")
  std::optional<double> value;  // numeric value in SI when the text is "<number> [unit]"
  std::optional<Unit> unit;     // the unit when one was given and known
};

struct Recording {
  std::string source;           // file name as given (for messages)
  std::vector<Column> columns;  // in file order
  std::vector<MetadataEntry> metadata;
  std::vector<std::string> comments;  // other '#' lines, without the '#'
  std::size_t rows = 0;               // rows kept (every column has this many values)
  std::size_t dropped_rows = 0;       // rows dropped for an empty or NaN cell

  // Source positions of the rows as read, for file:line:column messages downstream; empty in
  // a recording not made by the reader. Compact (about 1 byte per cell, against 8 for the
  // value): a new line run starts where a blank, comment or dropped line was skipped, so data
  // row r lies on line_runs[k].line + (r - line_runs[k].row) for the last run with row <= r;
  // cell_steps[r * fields + f] is the number of characters from the start of cell f - 1's
  // number (for f = 0: from column 0) to the start of cell f's, kLongStep when it is 255 or
  // more (the exact step then in long_steps, by cell index, ascending).
  struct LineRun {
    std::size_t row = 0;
    long line = 0;
  };
  static constexpr std::uint8_t kLongStep = 255;
  std::vector<LineRun> line_runs;
  std::size_t fields = 0;  // cells per data line (derived columns come after them)
  std::vector<std::uint8_t> cell_steps;
  std::vector<std::pair<std::size_t, long>> long_steps;

  // The column with `role`, or nullptr.
  const Column* Find(Role role) const;
  // Its values; empty span when the role is absent.
  std::span<const double> Values(Role role) const;
  bool Has(Role role) const { return Find(role) != nullptr; }

  // Where the value of `column` in data row `row` (< rows) was read; {0, 0} without source
  // positions (or when they no longer match `rows`).
  SourcePosition Locate(std::size_t row, const Column& column) const;
  // "source:line:column" of the value of `role` (which must be present) in data row `row`, or
  // "source: data row N" (1-based) without source positions: the prefix of a row-level message.
  std::string CellLocation(std::size_t row, Role role) const;

  // Metadata by normalised key; the numeric SI value when there is one.
  const MetadataEntry* FindMetadata(std::string_view key) const;
  std::optional<double> MetadataValue(std::string_view key) const;
};

}  // namespace valvemap

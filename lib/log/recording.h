// A rig recording after ingestion: columns of samples in SI with their roles, plus metadata.
// Produced by log/csv_reader.h; written by log/csv_writer.h (valvesim writes this format).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "log/column_role.h"
#include "log/units.h"

namespace valvemap {

struct Column {
  std::string header;          // as written, e.g. "dP (psi)"
  std::string name;            // header without the unit, trimmed: "dP"
  std::string unit_text;       // unit as written ("psi"), empty when none was given
  Unit unit;                   // the parsed unit (SI assumed when none was given)
  std::optional<Role> role;    // role assigned by alias or --column override
  std::vector<double> values;  // samples in SI (degC for temperature)
};

// "# key: value" lines before the header. Keys are normalised: lower case, runs of spaces,
// '-' and '_' folded to one '_' ("Supply pressure" -> "supply_pressure").
struct MetadataEntry {
  std::string key;                  // normalised key
  std::string raw_key;              // as written
  std::string text;                 // the value as written ("650 psi")
  std::optional<double> value;      // numeric value in SI when the text is "<number> [unit]"
  std::optional<Unit> unit;         // the unit when one was given and known
};

struct Recording {
  std::string source;               // file name as given (for messages)
  std::vector<Column> columns;      // in file order
  std::vector<MetadataEntry> metadata;
  std::vector<std::string> comments;  // other '#' lines, without the '#'
  std::size_t rows = 0;             // rows kept (every column has this many values)
  std::size_t dropped_rows = 0;     // rows dropped for an empty or NaN cell

  // The column with `role`, or nullptr.
  const Column* Find(Role role) const;
  // Its values; empty span when the role is absent.
  std::span<const double> Values(Role role) const;
  bool Has(Role role) const { return Find(role) != nullptr; }

  // Metadata by normalised key; the numeric SI value when there is one.
  const MetadataEntry* FindMetadata(std::string_view key) const;
  std::optional<double> MetadataValue(std::string_view key) const;
};

}  // namespace valvemap

// The signals a MAT or HDF5 file holds, whatever its layout, and the Recording made of them
// with the same roles, units, metadata and checks as a CSV file (log/csv_reader.h).
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "log/csv_reader.h"
#include "log/recording.h"

namespace valvemap {

// One column as a binary file holds it, in the unit it was written in.
struct NamedSignal {
  std::string header;          // the column's name, perhaps with a bracketed unit: "spool [mm]"
  std::string unit;            // from a `units` attribute or field; empty: the header's, if any
  std::string variable;        // where it was read, for messages: "q", "log.signals(2).values"
  std::vector<double> values;  // samples as written (not yet SI)
};

// A text variable or string attribute: "supply_pressure" = "6.89 MPa".
struct NamedText {
  std::string key;
  std::string text;
};

struct SignalTable {
  std::vector<NamedSignal> signals;  // in file order; all of one length (the readers check)
  std::vector<NamedText> texts;      // metadata candidates, in file order
};

// A variable that should hold one signal: its values when it is a real vector, else what it is.
struct SignalCandidate {
  NamedSignal signal;
  std::string got;  // empty for a real vector; else "a 3x2 complex matrix", "a 1x1 struct"
};

// The table of `candidates` (in file order) and `texts`. Every candidate must be a real vector
// of the length most of them have (ties: the first's):
//   file: variable 'q': expected a real vector of 1441 values, got a 3x2 complex matrix
//   file: variable 'q': expected a real vector of 1441 values, got a real vector of 1440 values
// and there must be one: "file: no numeric variables (found: 'name' (a 1x4 char array))", the
// list from `found` (every variable seen, with what it is).
Expected<SignalTable> TableFromCandidates(const std::string& source, std::vector<SignalCandidate> candidates,
                                          std::vector<NamedText> texts, const std::vector<std::string>& found);

// "3x2": dimensions as MATLAB prints them.
std::string ShapeText(const std::vector<std::size_t>& dims);

// "a real vector of 1440 values" (one dimension above 1, or 1x1) or "a 3x2 real matrix",
// "a 2x3x4 complex array": what a numeric variable of `dims` is, for the messages above.
std::string DescribeNumeric(const std::vector<std::size_t>& dims, bool complex);

// Builds the Recording of `table` read from `source`: roles (--column, aliases), units (--unit,
// the `unit`, the header's bracket, else SI with a warning), values to SI, metadata from the
// texts (log/csv_reader.h ParseMetadata), a row with a NaN dropped and counted (with `strict`
// an error), time strictly increasing, dp = p1 - p2, required roles. Messages name the variable:
//   file: variable 'x': unknown unit "furlong" (known: ...)
//   file: variable 't': time not strictly increasing (t = 0.1 s after 0.1 s, sample 3)
//   file: variable 'q': NaN at sample 17 (--strict)
//   file: no samples (every row has a NaN)
// Preconditions: `table.signals` is not empty and its signals have equal lengths.
Expected<Recording> RecordingFromSignals(const std::string& source, SignalTable table, const ReadOptions& options,
                                         std::vector<std::string>* warnings);

}  // namespace valvemap

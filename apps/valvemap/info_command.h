// valvemap info FILE... : what ingestion made of rig recordings, so a user can check them
// before fitting: rows, time span and sample rate, metadata, and per column its header, role,
// unit as written and min / max / mean in SI.
//
// JSON document (--json, -o), schema "valvemap/info/1":
//   schema      "valvemap/info/1"
//   provenance  base/provenance.h; options {"column": [...], "unit": [...], "strict": bool}
//   files[]     one per FILE, in the order given:
//     file             the path as given
//     rows             rows kept
//     dropped_rows     rows dropped for an empty or NaN cell
//     duration_s       last minus first time [s] (only with a time column)
//     sample_rate_hz   (rows - 1) / duration_s [Hz] (only with a time column and 2+ rows)
//     metadata[]       {key (normalised), raw_key, text, and when numeric value_si + si_unit}
//     comments[]       the other '#' lines before the header
//     columns[]        {header, variable (MAT/HDF5 only: where it was read, "run.x", "/run/x"),
//                       role (t, x, ... or null), unit (as written, "" when none), unit_used (the unit the values were read in: a --unit override, or the
//                       SI unit assumed), si_unit, min_si, max_si, mean_si}
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct InfoOptions {
  std::vector<std::string> files;
  cli::IngestOptions ingest;
  cli::OutputOptions output;
};

// Reads every file (warnings on stderr) and prints the table, or the JSON document with
// --json; writes the document to -o atomically. Exit 0, 2 on a bad flag value, 3 on bad input.
int RunInfo(const InfoOptions& options, std::ostream& out);

}  // namespace valvemap

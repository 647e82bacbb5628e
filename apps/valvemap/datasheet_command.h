// valvemap datasheet RUN... : the valve datasheet (ISO 10770-1 static figures, docs/datasheet.md)
// from the valve tests valvesim records (flow-triangle, pressure-gain, internal-leakage; each
// RUN names its test in a "# procedure:" line) and, with --frf, the -3 dB and -90 deg
// frequencies of a valvemap/frf/1 document.
//
//   valvemap datasheet RUN... [--frf DOC] [--rated-drop-MPa 7] [--rated-command-V V]
//                     [-o datasheet.json] [--json] [--plot datasheet.png]
//                     [--column ..] [--unit ..] [--strict]
//
// The document (schema valvemap/datasheet/1) is described field by field in
// lib/datasheet/datasheet_report.h. Exit codes: 0 ok; 2 bad flag; 3 bad input.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct DatasheetCommandOptions {
  std::vector<std::string> runs;
  std::string frf_path;  // optional valvemap/frf/1 document
  double rated_drop_MPa = 7.0;
  std::optional<double> rated_command_V;
  std::string plot_path;  // one-page PNG, written atomically when given
  cli::IngestOptions ingest;
  cli::OutputOptions output;
};

int RunDatasheet(const DatasheetCommandOptions& options, std::ostream& out);

}  // namespace valvemap

// valvemap predict MODEL RUN [-o out.csv] : the valve map's flow for every row of a recording.
//
// Writes the recording's columns (in their units) plus "q_model [L/min]" (eq 3.8) and, when the
// recording has a measured flow, "rsre_pct" (eq 3.15, NaN where Q = 0) - to out.csv atomically,
// else to stdout. With -o, a one-line summary (rows, mean and max %RSRE) goes to stdout.
// Rows off the model's branch or with dP <= 0 get q_model = 0 (counted in a warning).
// --flow-from-displacement COLUMN ... (valvemap/flow_source_options.h): the measured flow is the
// cylinder's displacement flow, written as "q_displacement [m^3/s]" with a "# flow_source:"
// metadata line, and the flow-source table follows the summary.
// Exit codes: 0 ok; 2 bad flag; 3 bad input (model or recording).
#pragma once

#include <iosfwd>
#include <string>

#include "common/cli.h"
#include "common/ingest_options.h"
#include "valvemap/flow_source_options.h"

namespace valvemap {

struct PredictCommandOptions {
  std::string model_path;
  std::string run_path;
  std::string output_path;
  cli::IngestOptions ingest;
  cli::FlowSourceOptions flow_source;
};

int RunPredict(const PredictCommandOptions& options, std::ostream& out);

}  // namespace valvemap

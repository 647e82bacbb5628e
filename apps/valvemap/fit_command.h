// valvemap fit RUN... : fit the modified orifice equation (thesis eq 3.8) to static-flow
// recordings (issue 4).
//
//   valvemap fit run.csv ... [--samples] [--branch positive|negative|mirrored] [--edge PA|AT|PB|BT]
//                [--weighting relative|absolute] [--loss none|huber|cauchy] [--start model.json]
//                [--uniform-weights] [--window-x-tol-mm T] [--window-dp-tol-mpa T]
//                [--window-min-s S] [--spool-tol-mm T] [--plot DIR] [-o model.json] [--json]
//                [--column ..] [--unit ..] [--strict]
//
// Prints the table (coefficients, standard errors, starts, identifiability, baselines, per-spool
// %RSRE, prediction band, the edge and its deadzone, orifice/edge_deadzone.h); --json prints the model document (lib/orifice/fit_report.h lists
// its fields), -o writes it atomically (only for a converged fit).
// Exit codes: 0 converged; 1 not converged or unidentifiable (the table says which coefficients
// and why; no model file written); 2 bad flag; 3 bad input.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct MapFitCommandOptions {
  std::vector<std::string> runs;
  bool samples = false;
  std::string branch;  // empty: none (an error if the data has x < 0)
  std::string edge;    // empty: the dp column (meter-in); else PA, AT, PB, BT (orifice/metering_edge.h)
  std::string weighting = "relative";
  std::string loss = "none";
  std::string start_path;
  bool uniform_weights = false;
  double window_x_tol_mm = 1e-2;
  double window_dp_tol_mpa = 5e-2;
  double window_min_s = 2.0;
  double spool_tol_mm = 1e-2;
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output;
};

int RunMapFit(const MapFitCommandOptions& options, std::ostream& out);

}  // namespace valvemap

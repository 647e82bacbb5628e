// valvemap fit RUN... : fit the modified orifice equation (thesis eq 3.8) to static-flow
// recordings (the map-fit acceptance).
//
//   valvemap fit run.csv ... [--samples] [--branch positive|negative|mirrored] [--edge PA|AT|PB|BT]
//                [--weighting relative|absolute] [--loss none|huber|cauchy] [--start model.json]
//                [--uniform-weights] [--fix Ck=VALUE]... [--window-x-tol-mm T] [--window-dp-tol-mpa T]
//                [--window-min-s S] [--spool-tol-mm T] [--plot DIR] [--bootstrap N [--seed S]]
//                [-o model.json] [--json]
//                [--flow-from-displacement COLUMN [--piston-area-m2 A] [--rod-area-m2 A]
//                 [--velocity-window-s W]] [--column ..] [--unit ..] [--strict]
//
// Prints the table (coefficients, standard errors, starts, identifiability, baselines, per-spool
// %RSRE, prediction band, the edge and its deadzone, orifice/edge_deadzone.h; with --bootstrap the
// linear and bootstrap 95 % intervals side by side); --json prints
// the model document (lib/orifice/fit_report.h lists its fields), -o writes it atomically (only
// for a converged fit). A degenerate best optimum is resolved by the fit (orifice_fit.h: other
// start, huber loss or reduced model), said in the table, the document's fit.resolution and a
// warning on stderr.
// Exit codes: 0 converged; 1 not converged or unidentifiable even after the resolution (the
// table says which coefficients and why; no model file written); 2 bad flag; 3 bad input.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"
#include "valvemap/flow_source_options.h"

namespace valvemap {

inline constexpr std::uint64_t kDefaultBootstrapSeed = 1;

struct MapFitCommandOptions {
  std::vector<std::string> runs;
  bool samples = false;
  bool held_spool = false;
  std::string branch;  // empty: none (an error if the data has x < 0)
  std::string edge;    // empty: the dp column (meter-in); else PA, AT, PB, BT (orifice/metering_edge.h)
  std::string weighting = "relative";
  std::string loss = "none";
  std::string start_path;
  bool uniform_weights = false;
  std::vector<std::string> fix;  // "Ck=VALUE", k in 1..6, VALUE SI (modified_orifice.h units)
  double window_x_tol_mm = 1e-2;
  double window_dp_tol_mpa = 5e-2;
  double window_min_s = 2.0;
  double spool_tol_mm = 1e-2;
  std::string plot_dir;
  std::optional<long long> bootstrap;  // replicates of the parametric bootstrap (orifice_bootstrap.h)
  std::optional<std::uint64_t> seed;   // its seed; default kDefaultBootstrapSeed
  cli::IngestOptions ingest;
  cli::FlowSourceOptions flow_source;
  cli::OutputOptions output;
};

int RunMapFit(const MapFitCommandOptions& options, std::ostream& out);

}  // namespace valvemap

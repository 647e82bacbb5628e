// sysid static FILE... --stage primary [--ramp FILE]... [--input v] [--output dp_pilot]
// Staircase tests at several supply pressures -> steady level per held command, a line dP(V)
// per supply pressure, the gain law K_p = a Ps + b (eq 2.17) with standard errors and R^2, the
// linear range (saturation beyond it); from --ramp tests the hysteresis in % of span.
// Document valvemap/primary-stage/1 (lib/stage/stage_documents.h). Exit 1 when the gain law's
// R^2 is below --min-r2 (default 0.95).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct StaticCommandOptions {
  std::vector<std::string> files;
  std::vector<std::string> ramps;
  std::string stage = "primary";
  std::string input = "v";
  std::string output = "dp_pilot";
  double settled_fraction = 0.5;
  double saturation_tolerance = 0.05;
  double min_r_squared = 0.95;
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output_options;
};

int RunStatic(const StaticCommandOptions& options, std::ostream& out);

}  // namespace valvemap

// sysid frf FILE... --input COLUMN --output COLUMN [--fit p2d] [--model DOC] [--ts S]
//            [--segment N] [--overlap F] [--points-per-decade N] [--min-coherence C]
//            [--band-hz LOW,HIGH] [--plot DIR] [--json] [-o FILE]
// The frequency response of any input/output record (lib/frf/frf_analysis.h): the H1 estimate
// by Welch averaging with its coherence, the -3 dB and -90 degree frequencies with their
// uncertainty, a process model fitted in the frequency domain (--fit, the names of sysid fit
// --model), the same figures from a time-domain model document (--model: sysid fit's
// process-model, sysid step's primary-stage or main-stage), and the rate-limit check. Several
// FILEs (same sample period) are averaged together. Document valvemap/frf/1; --plot writes
// DIR/frf-bode.png. A rate-limited output is a warning on stderr and a field of the document.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"
#include "frf/frf_analysis.h"

namespace valvemap {

struct FrfCommandOptions {
  std::vector<std::string> files;
  std::string input;
  std::string output;
  FrfOptions analysis;
  std::string model_document;   // --model: a time-domain model to compare
  std::optional<double> ts_s;   // sample period when the record has no time column
  std::vector<double> band_hz;  // --band-hz LOW,HIGH
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output_options;
};

int RunFrf(const FrfCommandOptions& options, std::ostream& out);

}  // namespace valvemap

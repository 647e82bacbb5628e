// sysid fit FILE... --input COLUMN --output COLUMN --model p1d|p2d|p2ud|p3d|arx:na,nb,nk
//            [--ts S] [--split F | --validate OTHER.csv...] [--no-offset] [--min-fit PCT] [--plot DIR]
// Several FILEs: one process model fitted to all (shared dynamics, an offset per record, each
// on its own time base: stage/process_fit.h); each --validate record gets its own offset with
// the dynamics held (stage/input_output_fit.h); fit % per record and overall.
// A process model (gain, up to three real poles or an underdamped pair, optional zero, dead
// time) or the ARX baseline for any input/output record, fitted on the estimation part and
// judged by SIMULATION (not one-step prediction) on the validation part. Document
// valvemap/process-model/1 (lib/stage/stage_documents.h). Exit 1 when the validation fit %
// (the estimation fit % without validation) is below --min-fit (default 0: worse than the mean),
// and, with no document written, when the data do not determine a process model's parameters
// (the shared singular-value check; the message names the weak direction in the parameters'
// names, sysid_common.h Undetermined).
#pragma once

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"

namespace valvemap {

struct FitCommandOptions {
  std::vector<std::string> files;  // fitting records
  std::string input;
  std::string output;
  std::string model = "p1d";
  std::optional<double> ts_s;         // sample period when the record has no time column
  std::optional<double> split;        // estimation fraction
  std::vector<std::string> validate;  // validation records
  bool no_offset = false;
  double min_fit_pct = 0.0;
  std::string plot_dir;
  cli::IngestOptions ingest;
  cli::OutputOptions output_options;
};

int RunFit(const FitCommandOptions& options, std::ostream& out);

}  // namespace valvemap

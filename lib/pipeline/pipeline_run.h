// Running a pipeline description (regress/manifest.h Pipeline; the bundled one is
// data/pipeline.toml): its steps in order, each a child process of a tool, in one work
// directory that then holds every document the steps wrote. `valvemap pipeline` (scripts/demo)
// and valvesim's closed-loop commands without documents run it; regression cases run the same
// steps through their `pipeline` key.
#pragma once

#include <iosfwd>
#include <string>

#include "base/error.h"
#include "regress/manifest.h"

namespace valvemap::pipeline {

struct PipelineRunOptions {
  std::string description_path;  // the pipeline description (TOML)
  std::string data_dir;          // {data}; empty: the description's directory
  std::string work_dir;          // {work}: created if missing; the steps' documents stay there
  std::string tools_dir;         // valvemap, sysid, valvesim; empty: base/tools_directory.h
  bool show_output = true;       // print each step's stdout after its command line

  // kUsage naming the field: an empty description or work directory, a tools directory that
  // is not a directory.
  Expected<void> Validate() const;
};

// Runs every step. On `out`: "$ valvemap fit {data}/sim-static/*.csv ..." (the step as written
// in the description) and, with show_output, what the step printed. kBadInput when the
// description is malformed (file:line:column) or a step fails ("pipeline.toml: step 2
// (valvemap fit) failed with exit code 3: <its stderr's tail>"); the documents written before
// stay in work_dir, the failed step's stderr in step<i>.stderr.
Expected<regress::Pipeline> RunPipeline(const PipelineRunOptions& options, std::ostream& out);

}  // namespace valvemap::pipeline

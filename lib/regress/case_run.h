// Running one regression case: its steps as child processes in a fresh work directory, then its
// checks on the documents they wrote (manifest.h describes cases, steps and checks).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/error.h"
#include "regress/check.h"
#include "regress/manifest.h"

namespace valvemap::regress {

struct CaseEnvironment {
  std::string tools_dir;     // where valvemap, sysid and valvesim are (absolute)
  std::string data_dir;      // {data} (absolute)
  std::string manifest_dir;  // expected files (kZoneIou) are relative to it
  std::string work_dir;      // {work}: the case's directory, emptied and created before step 1
  std::vector<std::pair<std::string, std::string>> environment;  // added to the children's
};

struct CaseResult {
  std::string name;
  bool steps_ok = false;               // every step ran and exited 0
  std::vector<CheckOutcome> outcomes;  // one per check, in manifest order (empty: a step failed)
  std::string message;                 // what failed, naming the case, the step or the figures
  double seconds = 0.0;                // wall time of the steps and checks

  bool pass() const;
};

// {data} and {work} substituted, then every argument with * ? or [ expanded as a glob (matches
// in byte order). Error message (not an Error: it becomes the case's failure) when a glob
// matches nothing: `no file matches "/d/sim-static/*.csv"`.
std::expected<std::vector<std::string>, std::string> ExpandArguments(const std::vector<std::string>& args,
                                                                     const std::string& data_dir,
                                                                     const std::string& work_dir);

// Where step `index` (0-based) writes its stdout, relative to the work directory: its "> FILE",
// else step<index + 1>.stdout.
std::string StepStdoutFile(const Step& step, std::size_t index);

// Runs step `index` (0-based) in environment.work_dir (which must exist), arguments expanded,
// stdout to StepStdoutFile, stderr to step<index + 1>.stderr, killed after `timeout_s`. The
// failure message when it cannot be started or exits non-zero, e.g. `step 2 (valvemap fit)
// failed with exit code 3: <the tail of its stderr>`.
std::expected<void, std::string> RunStep(const Step& step, std::size_t index, const CaseEnvironment& environment,
                                         double timeout_s);

// Runs the case; never throws. A step that cannot be started or exits non-zero fails the case
// with its command, exit status and the tail of its stderr in the message; the later steps and
// the checks are not run.
CaseResult RunCase(const Case& c, const CaseEnvironment& environment);

}  // namespace valvemap::regress

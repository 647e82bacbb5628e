// `valvemap regress`: run a manifest's cases (or one shard of them) on a pool of threads, each
// case launching its steps as child processes, with progress on a stream, and collect the
// results in manifest order (independent of which thread finished first).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "base/error.h"
#include "regress/case_run.h"
#include "regress/manifest.h"
#include "regress/shard.h"

namespace valvemap::regress {

// SOURCE_DATE_EPOCH given to every step when the caller's environment has none, so the dates
// in the documents (and anything digested) do not change from run to run (base/provenance.h).
inline constexpr const char* kDefaultSourceDateEpoch = "0";

struct RegressionOptions {
  std::string tools_dir;           // valvemap, sysid, valvesim (required, a directory)
  std::string data_dir;            // {data}; empty: the manifest's directory
  std::string work_dir;            // cases run in work_dir/<case>; empty: a temporary directory,
                                   // removed afterwards
  int jobs = 1;                    // cases run at once (>= 1)
  Shard shard;                     // 0/1: every case
  std::vector<std::string> cases;  // only these (by name, in manifest order); empty: all

  // kUsage error: jobs < 1, tools_dir not a directory, or a case name not in `manifest`.
  Expected<void> Validate(const Manifest& manifest) const;
};

struct RegressionResult {
  std::vector<const Case*> cases;   // the cases run, in manifest order
  std::vector<CaseResult> results;  // results[i] belongs to cases[i]
  double seconds = 0.0;             // wall time of the whole run
  int failed() const;               // cases that did not pass
};

// The cases `options` selects (its --case names and its shard), in manifest order.
std::vector<const Case*> SelectCases(const Manifest& manifest, const RegressionOptions& options);

// Runs the selected cases, those with the most steps first. Progress lines on `progress` as cases finish, e.g.
// "[3/9] fit pass 1.2 s" or "[4/9] zone FAIL 0.8 s: case "zone": figure ...".
Expected<RegressionResult> RunRegression(const Manifest& manifest, const RegressionOptions& options,
                                         std::ostream& progress);

}  // namespace valvemap::regress

// valvemap regress MANIFEST [--jobs N] [--shard I/N] [--junit FILE] [--update] [--case NAME]... [--list]
//   [--summary] ...    or    valvemap regress --merge SHARD.json... [--junit FILE] [-o FILE] [--summary]
//   [--data DIR] [--tools DIR] [--work DIR] [--json] [-o FILE]
// Runs the regression manifest (lib/regress/manifest.h): each case's steps as child processes
// of valvemap/sysid/valvesim (from --tools, default the directory of this executable), checks
// their figures, progress on stderr, the pass/fail table on stdout (--json: the document
// valvemap/regress/1, lib/regress/regress_report.h). Exit 0 all passed, 1 a regression (a failed
// step or check), 2 usage, 3 a bad manifest (file:line:column). --update rewrites the expected
// values in the manifest (atomically, comments kept) and prints what changed instead. --merge
// combines shards' documents (lib/regress/shard_merge.h) into what one run would print and exit with.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"

namespace valvemap {

struct RegressCommandOptions {
  std::string manifest_path;
  int jobs = 0;               // 0: one per hardware thread
  std::string shard = "0/1";  // I/N, I 0-based
  std::string junit_path;     // JUnit XML for CI servers, written atomically
  bool update = false;
  bool list = false;               // print the selected cases instead of running them
  std::vector<std::string> merge;  // --merge: shard documents to combine (no manifest)
  bool summary = false;            // the fleet summary after the table (lib/regress/fleet_summary.h)
  std::vector<std::string> cases;  // --case: only these
  std::string data_dir;            // {data}; empty: the manifest's directory
  std::string tools_dir;           // empty: the directory of the running executable
  std::string work_dir;            // keep the cases' outputs there; empty: a removed temp dir
  cli::OutputOptions output;
};

int RunRegress(const RegressCommandOptions& options, std::ostream& out);

}  // namespace valvemap

// A result document (valvemap/regress/1, regress_report.h) read back into the structures a run
// produces, so that a merged set of shards prints the same table, JUnit file, summary and exit
// code as one run of the whole manifest (shard_merge.h).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "base/error.h"
#include "regress/regression.h"

namespace valvemap::regress {

// What a document records: the manifest as far as the document names it (path, every case's
// name; the cases run with their checks), the shard and the run (no times: seconds are 0).
struct RegressionRecord {
  Manifest manifest;
  Shard shard;
  RegressionResult run;  // run.cases point into manifest.cases
};

// kBadInput error naming `source` and the field when the document lacks one or has another
// type, e.g. `shard_1.json: /cases/3/checks/0/pass: expected a boolean`.
Expected<std::unique_ptr<RegressionRecord>> ReadRegressionRecord(const nlohmann::ordered_json& document,
                                                                 const std::string& source);

}  // namespace valvemap::regress

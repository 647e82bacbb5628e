// Provenance block carried by every JSON document valvemap writes:
//   "provenance": {"tool": "valvemap fit", "version": "0.1.0",
//                  "inputs": [{"file": "run.csv", "sha256": "..."}],
//                  "options": {...}, "date": "2026-12-12T15:10:28Z"}
// The date is SOURCE_DATE_EPOCH (reproducible-builds.org convention) when that variable is set,
// so a run can be made byte-for-byte reproducible; otherwise the current UTC time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

// The toolkit's version, from the CMake project version.
const char* ToolkitVersion();

// UTC date-time "YYYY-MM-DDTHH:MM:SSZ" as described above.
std::string ProvenanceDate();

// Builds the provenance block. `tool` is e.g. "valvemap fit"; `input_files` are hashed (an
// unreadable file is a kBadInput error); `options` is recorded as given.
Expected<nlohmann::json> MakeProvenance(const std::string& tool, const std::vector<std::string>& input_files,
                                        const nlohmann::json& options);

}  // namespace valvemap

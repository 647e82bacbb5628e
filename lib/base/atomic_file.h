// Writing output files so that nothing is lost: the content goes to a temporary file in the
// same folder, which is renamed over the target only when it is complete. An existing file is
// therefore replaced only by a complete one, and a failed run leaves no partial output.
#pragma once

#include <string>
#include <string_view>

#include "base/error.h"

namespace valvemap {

// Writes `content` to `path` atomically (temp file + fsync + rename). Returns an Error of kind
// kBadInput naming the path and the system's reason when the folder is not writable.
Expected<void> WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace valvemap

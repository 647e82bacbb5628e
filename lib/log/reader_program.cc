#include "log/reader_program.h"

#include <unistd.h>

#include <cstdlib>

#include "base/tools_directory.h"

namespace valvemap {

Expected<std::string> ReaderProgram(const std::string& failure_prefix) {
  constexpr std::string_view kName = "valvemap-read";
  if (const char* named = std::getenv("VALVEMAP_READ"); named != nullptr && *named != '\0') {
    if (::access(named, X_OK) == 0) return std::string(named);
    return BadInput(failure_prefix + ": " + std::string(kName) + " not found at " + named + " (VALVEMAP_READ)");
  }
  const std::string directory = ToolsDirectory();
  const std::string path = directory + "/" + std::string(kName);
  if (!directory.empty() && ::access(path.c_str(), X_OK) == 0) return path;
  return BadInput(failure_prefix + ": " + std::string(kName) + " not found beside " + directory);
}

std::string ReadFailurePrefix(const std::string& source, RecordingFormat format) {
  return source + ": cannot be read as " + std::string(ToString(format));
}

std::string ParsingLibrary(RecordingFormat format) {
  return format == RecordingFormat::kHdf5 || format == RecordingFormat::kMat73 ? "HDF5 library" : "matio library";
}

}  // namespace valvemap

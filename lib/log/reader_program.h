// valvemap-read, the program that parses MAT and HDF5 recordings in a child process
// (log/isolated_reader.h), as the tools see it: where it is, and the texts both sides agree on.
#pragma once

#include <string>
#include <string_view>

#include "base/error.h"
#include "log/recording_format.h"

namespace valvemap {

// Its path: $VALVEMAP_READ when set (the tests and the fuzz harness, which do not run from the
// tools' directory), otherwise valvemap-read beside the running executable
// (base/tools_directory.h). Missing or not executable, exact texts:
//   file: cannot be read as HDF5: valvemap-read not found beside /usr/local/bin
//   file: cannot be read as HDF5: valvemap-read not found at /tmp/x (VALVEMAP_READ)
// `failure_prefix` begins them.
Expected<std::string> ReaderProgram(const std::string& failure_prefix);

// "file: cannot be read as MAT v7.3": how a failure of the reading process begins.
std::string ReadFailurePrefix(const std::string& source, RecordingFormat format);

// What parses `format`: "HDF5 library" (HDF5, MAT v7.3) or "matio library" (MAT v4, v5).
std::string ParsingLibrary(RecordingFormat format);

}  // namespace valvemap

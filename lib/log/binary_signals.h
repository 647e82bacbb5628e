// The work of valvemap-read (log/reader_program.h): a MAT (v4, v5, v7.3) or HDF5 recording
// parsed by matio or libhdf5, in the child process log/isolated_reader.h starts, its table
// replied to the parent. Only this program links those libraries.
#pragma once

#include <string>

namespace valvemap {

// Reads the MAT or HDF5 file at `path` (its format told by its bytes, log/recording_format.h),
// naming it `source` in messages (log/matlab_reader.h, log/hdf5_reader.h), and replies with
// ReplyToParent (log/isolated_reader.h), which ends the process.
[[noreturn]] void ReplyWithBinarySignals(const std::string& path, const std::string& source);

}  // namespace valvemap

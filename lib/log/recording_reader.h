// The one front every tool reads recordings through: CSV, MAT (v4, v5, v7.3) or HDF5, chosen
// by the file's bytes (log/recording_format.h), never by its name, into the same Recording.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "log/csv_reader.h"
#include "log/recording.h"

namespace valvemap {

// Reads the recording at `path` with `options` (roles, units, required roles as for CSV).
// Formats: CSV (log/csv_reader.h), MAT (log/matlab_reader.h), HDF5 (log/hdf5_reader.h).
// MAT and HDF5 files are parsed by valvemap-read in a child process (log/isolated_reader.h,
// log/reader_program.h). Errors name `path`; a file that is none of them:
//   file: not a recording: binary, with no MAT-file header, HDF5 signature or MAT v4 record
// Either the whole recording or an error: nothing partial.
Expected<Recording> ReadRecordingFile(const std::string& path, const ReadOptions& options,
                                      std::vector<std::string>* warnings);

// The same from bytes in memory (`source` names them in messages); MAT and HDF5 bytes are read
// through a temporary file (matio and HDF5 read by path), removed before it returns. The entry
// point of the readers' fuzz harness.
Expected<Recording> ParseRecordingBytes(std::string_view bytes, const std::string& source, const ReadOptions& options,
                                        std::vector<std::string>* warnings);

}  // namespace valvemap

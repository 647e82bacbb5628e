#include "log/binary_signals.h"

#include <filesystem>
#include <fstream>

#include "log/hdf5_reader.h"
#include "log/isolated_reader.h"
#include "log/matlab_reader.h"
#include "log/reader_program.h"
#include "log/recording_format.h"

namespace valvemap {

void ReplyWithBinarySignals(const std::string& path, const std::string& source) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kFormatProbeBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const RecordingFormat format = DetectRecordingFormat(head);
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, size_error);
  ReplyToParent(
      [&](std::vector<std::string>* warnings) -> Expected<SignalTable> {
        switch (format) {
          case RecordingFormat::kHdf5:
            return ReadHdf5Signals(path, source, warnings);
          case RecordingFormat::kMat4:
          case RecordingFormat::kMat5:
          case RecordingFormat::kMat73:
            return ReadMatlabSignals(path, source, format, warnings);
          case RecordingFormat::kCsv:
          case RecordingFormat::kBinary:
            break;
        }
        return BadInput(source + ": not a MAT or HDF5 file (" + std::string(ToString(format)) + ")");
      },
      size_error ? 0 : static_cast<std::size_t>(file_bytes), ReadFailurePrefix(source, format));
}

}  // namespace valvemap

#include "log/recording_reader.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "log/isolated_reader.h"
#include "log/reader_program.h"
#include "log/recording_format.h"
#include "log/signal_table.h"

namespace valvemap {
namespace {

Expected<Recording> ReadBinary(const std::string& path, const std::string& source, RecordingFormat format,
                               const ReadOptions& options, std::vector<std::string>* warnings) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (format == RecordingFormat::kBinary) {
    return BadInput(source + ": not a recording: binary, with no MAT-file header, HDF5 signature or MAT v4 record");
  }
  // Every MAT and HDF5 file in a child process, valvemap-read: libhdf5 is not safe on corrupt
  // files, and matio and libhdf5 with what they load would slow every command's start-up if
  // the tools linked them (log/isolated_reader.h). MAT v4 and v5 are bounded in it too.
  const std::string failure_prefix = ReadFailurePrefix(source, format);
  Expected<std::string> program = ReaderProgram(failure_prefix);
  if (!program) return std::unexpected(program.error());
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, size_error);
  Expected<SignalTable> table =
      ReadIsolated({*program, path, source}, size_error ? 0 : static_cast<std::size_t>(file_bytes), failure_prefix,
                   ParsingLibrary(format), warnings);
  if (!table) return std::unexpected(table.error());
  return RecordingFromSignals(source, std::move(*table), options, warnings);
}

}  // namespace

Expected<Recording> ReadRecordingFile(const std::string& path, const ReadOptions& options,
                                      std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path + ": " + std::strerror(errno));
  std::string head(kFormatProbeBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const RecordingFormat format = DetectRecordingFormat(head);
  if (format == RecordingFormat::kCsv) return ReadRecording(path, options, warnings);
  return ReadBinary(path, path, format, options, warnings);
}

Expected<Recording> ParseRecordingBytes(std::string_view bytes, const std::string& source, const ReadOptions& options,
                                        std::vector<std::string>* warnings) {
  const RecordingFormat format = DetectRecordingFormat(bytes.substr(0, kFormatProbeBytes));
  if (format == RecordingFormat::kCsv) return ParseRecording(bytes, source, options, warnings);
  // matio and HDF5 read files by path (HDF5 resolves it, so no /proc/self/fd name of a memory
  // file will do): a temporary file, removed before returning.
  std::string path = (std::filesystem::temp_directory_path() / "valvemap-recording-XXXXXX").string();
  const int fd = ::mkstemp(path.data());
  if (fd < 0) return BadInput(source + ": cannot make a temporary file: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  ::close(fd);
  Expected<Recording> recording = written == bytes.size()
                                      ? ReadBinary(path, source, format, options, warnings)
                                      : BadInput(source + ": cannot fill a temporary file: " + std::strerror(errno));
  ::unlink(path.c_str());
  return recording;
}

}  // namespace valvemap

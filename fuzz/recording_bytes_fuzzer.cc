// libFuzzer harness of the recording front (lib/log/recording_reader.h): CSV, MAT (v4, v5,
// v7.3) and HDF5 bytes, told apart by their content. Any bytes are either a recording or a
// bad-input error, never a crash, a sanitizer report, or a NaN sample in the result.
// The tools parse MAT and HDF5 in a child process, valvemap-read (log/isolated_reader.h): a
// sanitizer report there is the child's, printed by it, and the parent gets a bad-input error.
// That is what HDF5 and MAT v7.3 bytes go through here (libhdf5 is not memory-safe on them).
// MAT v4 and v5 bytes are parsed in this process instead (matio, bounded first by
// log/matlab_layout.h), so libFuzzer sees their coverage and a sanitizer report is a finding.
// Either way through a temporary file (both libraries read by path), removed before returning.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/no_nan.h"
#include "log/matlab_reader.h"
#include "log/recording_format.h"
#include "log/recording_reader.h"
#include "log/signal_table.h"

namespace {

valvemap::Expected<valvemap::Recording> ParseMatlabInProcess(std::string_view bytes, valvemap::RecordingFormat format,
                                                             std::vector<std::string>* warnings) {
  std::string path = (std::filesystem::temp_directory_path() / "valvemap-fuzz-XXXXXX").string();
  const int fd = ::mkstemp(path.data());
  if (fd < 0) __builtin_trap();
  if (::write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) __builtin_trap();
  ::close(fd);
  valvemap::Expected<valvemap::SignalTable> table = valvemap::ReadMatlabSignals(path, "fuzz.bin", format, warnings);
  ::unlink(path.c_str());
  if (!table) return std::unexpected(table.error());
  return valvemap::RecordingFromSignals("fuzz.bin", std::move(*table), {}, warnings);
}

}  // namespace

// The reading process of this build (the sanitized valvemap-read), unless one is named.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  ::setenv("VALVEMAP_READ", VALVEMAP_READ_PROGRAM, 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  const valvemap::RecordingFormat format =
      valvemap::DetectRecordingFormat(bytes.substr(0, valvemap::kFormatProbeBytes));
  if (format == valvemap::RecordingFormat::kMat4 || format == valvemap::RecordingFormat::kMat5) {
    TrapOnNan(ParseMatlabInProcess(bytes, format, &warnings));
  } else {
    TrapOnNan(valvemap::ParseRecordingBytes(bytes, "fuzz.bin", {}, &warnings));
  }
  return 0;
}

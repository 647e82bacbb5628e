// libFuzzer harness of the recording front (lib/log/recording_reader.h): CSV, MAT (v4, v5,
// v7.3) and HDF5 bytes, told apart by their content. Any bytes are either a recording or a
// bad-input error, never a crash, a sanitizer report, or a NaN sample in the result.
// ParseRecordingBytes hands MAT and HDF5 bytes to matio and HDF5 through a temporary file
// (both libraries read by path), removed before it returns; the harness writes nothing else.
// HDF5 and MAT v7.3 bytes are parsed in a forked child (log/isolated_reader.h): a sanitizer
// report there is libhdf5's, printed by the child, and the parent gets a bad-input error.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/no_nan.h"
#include "log/recording_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  TrapOnNan(valvemap::ParseRecordingBytes(bytes, "fuzz.bin", {}, &warnings));
  return 0;
}

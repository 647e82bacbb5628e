// libFuzzer harness of the CSV reader (lib/log/csv_reader.h): any bytes are either a recording
// or a bad-input error, never a crash, a sanitizer report, or a NaN sample in the result.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz/no_nan.h"
#include "log/csv_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  // As `valvemap info` reads it (no role required), then as `valvemap fit --strict` does.
  TrapOnNan(valvemap::ParseRecording(text, "fuzz.csv", {}, &warnings));
  valvemap::ReadOptions strict;
  strict.strict = true;
  strict.required_roles = {valvemap::Role::kSpool, valvemap::Role::kPressureDrop, valvemap::Role::kFlow};
  TrapOnNan(valvemap::ParseRecording(text, "fuzz.csv", strict, &warnings));
  return 0;
}

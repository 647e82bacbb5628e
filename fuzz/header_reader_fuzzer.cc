// libFuzzer harness of the generated-header reader (lib/proof/header_reader.h): any bytes are
// either runtime parameters or a bad-input error with its place, never a crash or a sanitizer
// report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "proof/header_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)valvemap::proof::ParseExportedHeader(text, "fuzz.h");
  return 0;
}

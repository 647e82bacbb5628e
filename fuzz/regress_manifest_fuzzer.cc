// libFuzzer harness of the regression manifest (lib/regress/manifest.h): any bytes are either a
// manifest or a bad-input error with its place, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "regress/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Only the text is parsed; the path gives the manifest's directory and is never opened.
  (void)valvemap::regress::ParseManifest(text, "fuzz/regress.toml");
  return 0;
}

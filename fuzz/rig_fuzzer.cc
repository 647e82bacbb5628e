// libFuzzer harness of the rig description (lib/sim/rig.h, valvemap/rig/1): any bytes are either
// a rig that passes Rig::Validate or a bad-input error, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/json_document.h"
#include "sim/rig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // As ReadRig does, from memory.
  valvemap::Expected<nlohmann::ordered_json> document = valvemap::ParseDocument(text, "fuzz.json", "rig", 1);
  if (!document) return 0;
  valvemap::Expected<valvemap::sim::Rig> rig = valvemap::sim::RigFromJson(*document, "fuzz.json");
  if (rig && !rig->Validate()) __builtin_trap();  // RigFromJson returns validated rigs only
  return 0;
}

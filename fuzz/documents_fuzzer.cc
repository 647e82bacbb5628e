// libFuzzer harness of the JSON documents `valvemap export` reads: the valve map
// (valvemap/orifice-model/1), the zone (valvemap/zone/1), the controller (valvemap/controller/1)
// and the valve-plant corners (valvemap/valve-plant/1). Any bytes are either accepted or a
// bad-input error, never a crash or a sanitizer report. Every reader sees every document that
// carries one of the four schemas, so each reader also meets the others' fields.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/json_document.h"
#include "design/controller_document.h"
#include "export/runtime_parameters.h"
#include "orifice/orifice_model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Parsed as each reader's Read* parses it (syntax, nesting, schema); a document any of them
  // accepts goes to every reader.
  for (const char* kind : {"orifice-model", "zone", "controller", "valve-plant"}) {
    valvemap::Expected<nlohmann::ordered_json> document = valvemap::ParseDocument(text, "fuzz.json", kind, 1);
    if (!document) continue;
    if (auto model = valvemap::OrificeModelFromDocument(*document, "fuzz.json")) {
      for (double c : model->model.c) {
        if (!std::isfinite(c)) __builtin_trap();  // the reader promises six finite coefficients
      }
    }
    (void)valvemap::ExportZoneFromDocument(*document, "fuzz.json");
    (void)valvemap::ControllerParametersFromDocument(*document, "fuzz.json");
    (void)valvemap::DesignCornersFromDocument(*document, "fuzz.json");
    return 0;
  }
  return 0;
}

// libFuzzer harness of the JSON documents `valvemap export` reads: the valve map
// (valvemap/orifice-model/1), the zone (valvemap/zone/1), the controller (valvemap/controller/1)
// and the valve-plant corners (valvemap/valve-plant/1). Any bytes are either accepted or a
// bad-input error, never a crash or a sanitizer report. Every reader sees every input that is
// JSON, whatever its schema, so the fuzzer need not guess a schema name to reach the fields.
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
  // The schema check as each reader's Read* makes it (the result is only the schema verdict).
  for (const char* kind : {"orifice-model", "zone", "controller", "valve-plant"}) {
    (void)valvemap::ParseDocument(text, "fuzz.json", kind, 1);
  }
  // Not JSON: ParseDocument above reported it (parsed here without exceptions).
  const nlohmann::ordered_json document = nlohmann::ordered_json::parse(text, nullptr, false);
  if (document.is_discarded()) return 0;
  if (auto model = valvemap::OrificeModelFromDocument(document, "fuzz.json")) {
    for (double c : model->model.c) {
      if (!std::isfinite(c)) __builtin_trap();  // the reader promises six finite coefficients
    }
  }
  (void)valvemap::ExportZoneFromDocument(document, "fuzz.json");
  (void)valvemap::ControllerParametersFromDocument(document, "fuzz.json");
  (void)valvemap::DesignCornersFromDocument(document, "fuzz.json");
  return 0;
}

// Reads the generated C header (`valvemap export`, export/c_header.h) back into the runtime's
// structs, so that the closed loop can run exactly what a controller build compiles. The header
// is our own format: `static const <vm type> <prefix>_<name> = { ... };` declarations with
// brace-nested numeric initializers (%.17g, round-trip exact), comments and preprocessor lines
// around them. Recognised: vm_valve_map <prefix>_map, vm_metering <prefix>_metering,
// vm_first_order_inverse_params <prefix>_first_order_inverse, vm_zone <prefix>_zone (optional),
// vm_spool_controller <prefix>_spool_controller (optional), vm_real <prefix>_preview_s (optional:
// the feedforward's preview; 0 when absent, as in headers from before it), vm_real
// <prefix>_reversal_lead_s (optional, the same way), vm_arm <prefix>_arm (optional: the machine's
// arm; without it the closed loop takes the arm from the rig).
#pragma once

#include <string>

#include "base/error.h"
#include "export/runtime_parameters.h"

namespace valvemap::proof {

// Parses `text`; `source` names it in messages. kBadInput "source:line:column: expected ..."
// on a token or initializer that does not fit (wrong count of values, a value that is not a
// finite number, a missing map or metering declaration).
Expected<RuntimeParameters> ParseExportedHeader(const std::string& text, const std::string& source);

// Reads the file at `path` and parses it (kBadInput when unreadable).
Expected<RuntimeParameters> ReadExportedHeader(const std::string& path);

}  // namespace valvemap::proof

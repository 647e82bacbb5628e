// The generated C header (valvemap export): one self-contained file a controller build
// includes. It includes the runtime's header, whose types it uses, and holds
//  - a banner with the tool, its version, every input's SHA-256 and the date (provenance);
//  - an include guard and dimension macros, every symbol prefixed with `prefix`;
//  - static const structs of the runtime's types: the valve map and its data domain, the
//    bidirectional metering, the first-order solver gain, and when given the zone (polygons
//    and rectangle) and the spool controller (reference model, gains, limits);
//  - values printed with round-trip precision (%.17g), units in comments.
// Valid C99 and C++; compiled as both by lib/export/test.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "base/error.h"
#include "export/runtime_parameters.h"

namespace valvemap {

// True when `prefix` is a C identifier (letters, digits, underscore; not starting with a digit).
bool IsCIdentifier(const std::string& prefix);

// The header text. `provenance` is a base/provenance.h block (tool, version, inputs, date).
// Precondition: IsCIdentifier(prefix).
std::string CHeaderText(const RuntimeParameters& parameters, const std::string& prefix,
                        const nlohmann::json& provenance);

}  // namespace valvemap

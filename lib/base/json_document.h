// Serialising the JSON documents valvemap writes (models, zones, reports).
// Every document carries "schema": "valvemap/<kind>/<version>" and a provenance block
// (base/provenance.h). A document holding a non-finite number is refused: NaN is never
// written into a model (nlohmann_json would silently print it as null).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "base/error.h"

namespace valvemap {

// "valvemap/<kind>/<version>", e.g. SchemaName("orifice-model", 1).
std::string SchemaName(const std::string& kind, int version);

// Pretty-printed (2-space indent, keys in insertion order as built, numbers with round-trip
// precision) text of `document` plus a trailing newline. kCheckFailed error naming the JSON
// pointer of the first NaN or infinity.
Expected<std::string> SerializeDocument(const nlohmann::ordered_json& document);

// Parses document `text` and checks its schema kind (any version up to `max_version`);
// `source` names it in messages. kBadInput error with source:line:column on a parse error, or
// naming the schema found and expected.
Expected<nlohmann::ordered_json> ParseDocument(std::string_view text, const std::string& source,
                                               const std::string& kind, int max_version);

// Reads the file at `path` ("cannot open PATH" when unreadable) and parses it as ParseDocument.
Expected<nlohmann::ordered_json> ReadDocument(const std::string& path, const std::string& kind, int max_version);

}  // namespace valvemap

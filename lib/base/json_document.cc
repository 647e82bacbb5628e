#include "base/json_document.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace valvemap {
namespace {

// JSON pointer of the first non-finite number in `node`, if any.
std::optional<std::string> FindNonFinite(const nlohmann::ordered_json& node,
                                         const std::string& pointer) {
  if (node.is_number_float()) {
    if (!std::isfinite(node.get<double>())) return pointer.empty() ? "/" : pointer;
  } else if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (auto found = FindNonFinite(value, pointer + "/" + key)) return found;
    }
  } else if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (auto found = FindNonFinite(node[i], pointer + "/" + std::to_string(i))) return found;
    }
  }
  return std::nullopt;
}

}  // namespace

std::string SchemaName(const std::string& kind, int version) {
  return "valvemap/" + kind + "/" + std::to_string(version);
}

Expected<std::string> SerializeDocument(const nlohmann::ordered_json& document) {
  if (auto where = FindNonFinite(document, "")) {
    return CheckFailed("refusing to write a non-finite number at " + *where);
  }
  return document.dump(2) + "\n";
}

Expected<nlohmann::ordered_json> ReadDocument(const std::string& path, const std::string& kind,
                                              int max_version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  nlohmann::ordered_json document;
  try {
    document = nlohmann::ordered_json::parse(content);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte offset -> line and column for the file:line:column convention.
    long line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < content.size(); ++i) {
      if (content[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return BadInputAt(path, line, column, "expected valid JSON (" + std::string(e.what()) + ")");
  }
  const std::string prefix = "valvemap/" + kind + "/";
  const std::string schema =
      document.contains("schema") && document["schema"].is_string() ? document["schema"].get<std::string>() : "";
  bool version_ok = false;
  if (schema.rfind(prefix, 0) == 0) {
    const std::string version = schema.substr(prefix.size());
    version_ok = !version.empty() && version.find_first_not_of("0123456789") == std::string::npos &&
                 std::stoi(version) >= 1 && std::stoi(version) <= max_version;
  }
  if (!version_ok) {
    return BadInput(path + ": expected a document with schema \"" + SchemaName(kind, max_version) +
                    "\", found " + (schema.empty() ? "no schema" : "\"" + schema + "\""));
  }
  return document;
}

}  // namespace valvemap

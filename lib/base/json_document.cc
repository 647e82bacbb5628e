#include "base/json_document.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

namespace valvemap {
namespace {

// JSON pointer of the first non-finite number in `node`, if any.
std::optional<std::string> FindNonFinite(const nlohmann::ordered_json& node, const std::string& pointer) {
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

// 1-based line and column of byte `offset` of `text`, for the file:line:column convention.
std::pair<long, long> LineAndColumn(std::string_view text, std::size_t offset) {
  long line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// Deepest nesting of arrays and objects a document may have: ours nest four levels (a zone's
// polygons), and copying or walking a value recurses once per level, so a file of a million
// '[' would overflow the stack instead of being bad input.
constexpr int kMaxNesting = 100;

// Offset of the bracket that opens level kMaxNesting + 1 (outside strings), if any.
std::optional<std::size_t> TooDeep(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) return i;
    } else if (c == ']' || c == '}') {
      --depth;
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

Expected<nlohmann::ordered_json> ParseDocument(std::string_view text, const std::string& source,
                                               const std::string& kind, int max_version) {
  if (const std::optional<std::size_t> at = TooDeep(text)) {
    const auto [line, column] = LineAndColumn(text, *at);
    return BadInputAt(source, line, column,
                      "expected at most " + std::to_string(kMaxNesting) + " levels of nested arrays and objects");
  }
  nlohmann::ordered_json document;
  try {
    document = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, column] = LineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    return BadInputAt(source, line, column, "expected valid JSON (" + std::string(e.what()) + ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond double's range ("1e999"): the library names the number, not its offset,
    // so the place is the number's first occurrence in the text.
    const std::string what = e.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    const std::size_t at = open < close ? text.find(what.substr(open + 1, close - open - 1)) : 0;
    const auto [line, column] = LineAndColumn(text, at == std::string_view::npos ? 0 : at);
    return BadInputAt(source, line, column, "expected a number within the range of a double (" + what + ")");
  }
  const std::string prefix = "valvemap/" + kind + "/";
  const std::string schema =
      document.contains("schema") && document["schema"].is_string() ? document["schema"].get<std::string>() : "";
  bool version_ok = false;
  if (schema.rfind(prefix, 0) == 0) {
    // Compared as digits, not converted: a version too long for an int is simply not known.
    const std::string version = schema.substr(prefix.size());
    const std::string newest = std::to_string(max_version);
    version_ok = !version.empty() && version[0] != '0' &&
                 version.find_first_not_of("0123456789") == std::string::npos &&
                 (version.size() < newest.size() || (version.size() == newest.size() && version <= newest));
  }
  if (!version_ok) {
    return BadInput(source + ": expected a document with schema \"" + SchemaName(kind, max_version) + "\", found " +
                    (schema.empty() ? "no schema" : "\"" + schema + "\""));
  }
  return document;
}

Expected<nlohmann::ordered_json> ReadDocument(const std::string& path, const std::string& kind, int max_version) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path);
  std::stringstream text;
  text << in.rdbuf();
  return ParseDocument(text.str(), path, kind, max_version);
}

}  // namespace valvemap

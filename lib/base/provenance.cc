#include "base/provenance.h"

#include <cstdlib>
#include <ctime>

#include "base/sha256.h"

namespace valvemap {

const char* ToolkitVersion() { return VALVEMAP_VERSION; }

std::string ProvenanceDate() {
  std::time_t when = std::time(nullptr);
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch != nullptr && *epoch != '\0') {
    char* end = nullptr;
    const long long seconds = std::strtoll(epoch, &end, 10);
    if (end != nullptr && *end == '\0' && seconds >= 0) when = static_cast<std::time_t>(seconds);
  }
  std::tm utc{};
  gmtime_r(&when, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

Expected<nlohmann::json> MakeProvenance(const std::string& tool, const std::vector<std::string>& input_files,
                                        const nlohmann::json& options) {
  nlohmann::json inputs = nlohmann::json::array();
  for (const std::string& file : input_files) {
    Expected<std::string> hash = Sha256HexOfFile(file);
    if (!hash) return std::unexpected(hash.error());
    inputs.push_back({{"file", file}, {"sha256", *hash}});
  }
  return nlohmann::json{{"tool", tool},
                        {"version", ToolkitVersion()},
                        {"inputs", std::move(inputs)},
                        {"options", options},
                        {"date", ProvenanceDate()}};
}

}  // namespace valvemap

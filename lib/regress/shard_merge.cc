#include "regress/shard_merge.h"

#include <map>

#include "base/json_document.h"
#include "regress/regress_report.h"
#include "regress/shard.h"

namespace valvemap::regress {
namespace {

using Json = nlohmann::ordered_json;

// Digits of a SHA-256 enough to tell manifests apart in a message.
constexpr std::size_t kDigestDigits = 12;

std::string ShardText(int index, int count) { return std::to_string(index) + "/" + std::to_string(count); }

std::string Text(const Json& document, const char* key) {
  return document.contains(key) && document[key].is_string() ? document[key].get<std::string>() : std::string();
}

int Number(const Json& document, const char* key) {
  const Json& shard = document.value("shard", Json::object());
  return shard.contains(key) && shard[key].is_number_integer() ? shard[key].get<int>() : -1;
}

}  // namespace

Expected<Json> MergeShardDocuments(const std::vector<ShardDocument>& shards) {
  if (shards.empty()) return UsageError("--merge: expected at least one shard document");
  const ShardDocument& first = shards.front();
  const std::string manifest = Text(first.document, "manifest");
  const std::string digest = Text(first.document, "manifest_sha256");
  const int count = Number(first.document, "count");
  for (const ShardDocument& shard : shards) {
    const Json& d = shard.document;
    if (Text(d, "manifest_sha256").empty() || !d.contains("manifest_cases") || !d.contains("cases") ||
        Number(d, "index") < 0 || Number(d, "count") < 1) {
      return BadInput(shard.path +
                      ": expected a shard's document (valvemap regress --shard I/N -o FILE), "
                      "with manifest_sha256, manifest_cases, shard and cases");
    }
    if (Text(d, "manifest_sha256") != digest) {
      return BadInput(shard.path + ": from another manifest: SHA-256 " +
                      Text(d, "manifest_sha256").substr(0, kDigestDigits) + " of " + Text(d, "manifest") + ", not " +
                      digest.substr(0, kDigestDigits) + " of " + manifest + " (" + first.path + ")");
    }
    if (d["manifest_cases"] != first.document["manifest_cases"]) {
      return BadInput(shard.path + ": " + manifest + " expanded to other cases than in " + first.path +
                      " (another --data?)");
    }
    if (Number(d, "count") != count) {
      return BadInput(shard.path + ": shard " + ShardText(Number(d, "index"), Number(d, "count")) +
                      ", not one of the " + std::to_string(count) + " shards of " + first.path);
    }
  }
  std::map<int, const ShardDocument*> by_index;
  for (const ShardDocument& shard : shards) {
    const int index = Number(shard.document, "index");
    const auto [at, inserted] = by_index.emplace(index, &shard);
    if (!inserted) {
      return BadInput("shard " + ShardText(index, count) + " given twice: " + at->second->path + " and " + shard.path);
    }
  }
  std::string missing;
  int missing_count = 0;
  for (int index = 0; index < count; ++index) {
    if (by_index.contains(index)) continue;
    missing += (missing.empty() ? "" : ", ") + ShardText(index, count);
    ++missing_count;
  }
  if (!missing.empty()) {
    return BadInput(std::string(missing_count > 1 ? "missing shards " : "missing shard ") + missing + " of " +
                    manifest);
  }

  // Every case of the manifest from the shard it hashes to, exactly once.
  std::map<std::string, const Json*> results;
  for (const auto& [index, shard] : by_index) {
    const Shard which{index, count};
    std::size_t own = 0;
    for (const Json& name : shard->document["manifest_cases"]) own += InShard(name.get<std::string>(), which) ? 1 : 0;
    std::size_t held = 0;
    for (const Json& c : shard->document["cases"]) {
      const std::string name = c.value("name", std::string());
      if (InShard(name, which) && results.emplace(name, &c).second) ++held;
    }
    if (held != own || shard->document["cases"].size() != own) {
      return BadInput(shard->path + ": shard " + ShardText(index, count) + " holds " +
                      std::to_string(shard->document["cases"].size()) + " of its " + std::to_string(own) +
                      " cases (was it run with --case?)");
    }
  }
  Json merged;
  merged["schema"] = SchemaName(kRegressKind, kRegressVersion);
  merged["manifest"] = manifest;
  merged["manifest_sha256"] = digest;
  merged["manifest_cases"] = first.document["manifest_cases"];
  merged["shard"] = {{"index", 0}, {"count", 1}};
  Json cases = Json::array();
  int passed = 0;
  for (const Json& name : first.document["manifest_cases"]) {
    const Json& c = *results.at(name.get<std::string>());
    passed += c.value("pass", false) ? 1 : 0;
    cases.push_back(c);
  }
  merged["cases_run"] = cases.size();
  merged["passed"] = passed;
  merged["failed"] = static_cast<int>(cases.size()) - passed;
  merged["cases"] = std::move(cases);
  return merged;
}

}  // namespace valvemap::regress

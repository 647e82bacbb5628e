#include "regress/regress_record.h"

#include <complex>
#include <map>
#include <type_traits>
#include <utility>

namespace valvemap::regress {
namespace {

using Json = nlohmann::ordered_json;

// Reads fields of one document, naming its JSON pointer in every error.
class RecordReader {
 public:
  explicit RecordReader(std::string source) : source_(std::move(source)) {}

  std::unexpected<Error> Wrong(const std::string& pointer, const std::string& expected) const {
    return BadInput(source_ + ": " + pointer + ": expected " + expected);
  }

  template <typename T>
  Expected<T> Get(const Json& object, const std::string& pointer, const char* key, const std::string& what) const {
    const std::string at = pointer + "/" + key;
    if (!object.is_object() || !object.contains(key)) return Wrong(at, what);
    const Json& value = object[key];
    const bool ok = std::is_same_v<T, bool>          ? value.is_boolean()
                    : std::is_same_v<T, std::string> ? value.is_string()
                    : std::is_same_v<T, int>         ? value.is_number_integer()
                                                     : value.is_number();
    if (!ok) return Wrong(at, what);
    return value.get<T>();
  }

  Expected<std::vector<std::complex<double>>> Poles(const Json& value, const std::string& at) const {
    std::vector<std::complex<double>> poles;
    if (!value.is_array()) return Wrong(at, "poles as [[re, im], ...]");
    for (const Json& pole : value) {
      if (!pole.is_array() || pole.size() != 2 || !pole[0].is_number() || !pole[1].is_number()) {
        return Wrong(at, "poles as [[re, im], ...]");
      }
      poles.emplace_back(pole[0].get<double>(), pole[1].get<double>());
    }
    return poles;
  }

  // One entry of a case's "checks": the check as the manifest held it and its outcome.
  Expected<std::pair<Check, CheckOutcome>> ReadCheck(const Json& entry, const std::string& at) const {
    Check check;
    CheckOutcome outcome;
    for (auto [key, field] : {std::pair{"figure", &check.figure}, std::pair{"document", &check.document},
                              std::pair{"pointer", &check.pointer}, std::pair{"unit", &check.unit},
                              std::pair{"message", &outcome.message}}) {
      Expected<std::string> text = Get<std::string>(entry, at, key, "a string");
      if (!text) return std::unexpected(text.error());
      *field = *text;
    }
    Expected<std::string> kind = Get<std::string>(entry, at, "tolerance_kind", "a tolerance kind");
    if (!kind) return std::unexpected(kind.error());
    if (*kind == ToString(ToleranceKind::kLimits)) {
      check.kind = ToleranceKind::kLimits;
    } else if (Expected<ToleranceKind> parsed = ToleranceKindFromString(*kind)) {
      check.kind = *parsed;
    } else {
      return Wrong(at + "/tolerance_kind", "a tolerance kind, got \"" + *kind + "\"");
    }
    Expected<bool> pass = Get<bool>(entry, at, "pass", "a boolean");
    if (!pass) return std::unexpected(pass.error());
    outcome.pass = *pass;
    const Json& tolerance = entry.value("tolerance", Json());
    if (tolerance.is_number()) check.tolerance = tolerance.get<double>();
    const Json& expected = entry.value("expected", Json());
    const Json& measured = entry.value("measured", Json());
    outcome.measured_available = !measured.is_null();
    switch (check.kind) {
      case ToleranceKind::kPoles: {
        Expected<std::vector<std::complex<double>>> poles = Poles(expected, at + "/expected");
        if (!poles) return std::unexpected(poles.error());
        check.expected_poles = *poles;
        if (outcome.measured_available) {
          Expected<std::vector<std::complex<double>>> got = Poles(measured, at + "/measured");
          if (!got) return std::unexpected(got.error());
          outcome.measured_poles = *got;
        }
        break;
      }
      case ToleranceKind::kSha256: {
        Expected<std::string> from = Get<std::string>(entry, at, "sha256_from", "a string");
        if (!from) return std::unexpected(from.error());
        check.digest_from = *from;
        if (!expected.is_string()) return Wrong(at + "/expected", "a digest");
        check.expected_text = expected.get<std::string>();
        if (outcome.measured_available) {
          if (!measured.is_string()) return Wrong(at + "/measured", "a digest");
          outcome.measured_text = measured.get<std::string>();
        }
        break;
      }
      default:
        if (check.kind == ToleranceKind::kZoneIou) {
          if (!expected.is_string()) return Wrong(at + "/expected", "the expected zone's file");
          check.expected_text = expected.get<std::string>();
        } else if (check.kind == ToleranceKind::kLimits) {
          for (auto [key, limit] : {std::pair{"min", &check.minimum}, std::pair{"max", &check.maximum}}) {
            const Json& value = entry.value(key, Json());
            if (value.is_number()) *limit = value.get<double>();
          }
          if (!check.minimum && !check.maximum) return Wrong(at + "/min", "a number in min or max");
        } else {
          if (!expected.is_number()) return Wrong(at + "/expected", "a number");
          check.expected = expected.get<double>();
        }
        if (outcome.measured_available) {
          if (!measured.is_number()) return Wrong(at + "/measured", "a number or null");
          outcome.measured = measured.get<double>();
        }
        if (check.kind == ToleranceKind::kSigma && entry.contains("sigma") && entry["sigma"].is_number()) {
          outcome.sigma = entry["sigma"].get<double>();
        }
    }
    return std::pair{std::move(check), std::move(outcome)};
  }

 private:
  std::string source_;
};

}  // namespace

Expected<std::unique_ptr<RegressionRecord>> ReadRegressionRecord(const Json& document, const std::string& source) {
  const RecordReader reader(source);
  auto record = std::make_unique<RegressionRecord>();
  Expected<std::string> path = reader.Get<std::string>(document, "", "manifest", "the manifest's path");
  if (!path) return std::unexpected(path.error());
  record->manifest.path = *path;
  const Json& shard = document.value("shard", Json());
  Expected<int> index = reader.Get<int>(shard, "/shard", "index", "an integer");
  if (!index) return std::unexpected(index.error());
  Expected<int> count = reader.Get<int>(shard, "/shard", "count", "an integer");
  if (!count) return std::unexpected(count.error());
  record->shard = {*index, *count};
  if (!document.contains("manifest_cases") || !document["manifest_cases"].is_array()) {
    return reader.Wrong("/manifest_cases", "the manifest's case names");
  }
  std::map<std::string, std::size_t> at;
  for (const Json& name : document["manifest_cases"]) {
    if (!name.is_string()) return reader.Wrong("/manifest_cases", "the manifest's case names");
    at.emplace(name.get<std::string>(), record->manifest.cases.size());
    Case c;
    c.name = name.get<std::string>();
    record->manifest.cases.push_back(std::move(c));
  }
  if (!document.contains("cases") || !document["cases"].is_array()) return reader.Wrong("/cases", "an array of cases");
  std::vector<std::size_t> run_indices;
  for (std::size_t i = 0; i < document["cases"].size(); ++i) {
    const Json& entry = document["cases"][i];
    const std::string pointer = "/cases/" + std::to_string(i);
    Expected<std::string> name = reader.Get<std::string>(entry, pointer, "name", "a string");
    if (!name) return std::unexpected(name.error());
    const auto found = at.find(*name);
    if (found == at.end()) return reader.Wrong(pointer + "/name", "a case of /manifest_cases, got \"" + *name + "\"");
    Case& c = record->manifest.cases[found->second];
    CaseResult result;
    result.name = *name;
    Expected<std::string> description = reader.Get<std::string>(entry, pointer, "description", "a string");
    if (!description) return std::unexpected(description.error());
    c.description = *description;
    Expected<bool> steps_ok = reader.Get<bool>(entry, pointer, "steps_ok", "a boolean");
    if (!steps_ok) return std::unexpected(steps_ok.error());
    result.steps_ok = *steps_ok;
    Expected<std::string> message = reader.Get<std::string>(entry, pointer, "message", "a string");
    if (!message) return std::unexpected(message.error());
    result.message = *message;
    if (!entry.contains("checks") || !entry["checks"].is_array()) return reader.Wrong(pointer + "/checks", "an array");
    for (std::size_t k = 0; k < entry["checks"].size(); ++k) {
      auto read = reader.ReadCheck(entry["checks"][k], pointer + "/checks/" + std::to_string(k));
      if (!read) return std::unexpected(read.error());
      c.checks.push_back(std::move(read->first));
      result.outcomes.push_back(std::move(read->second));
    }
    run_indices.push_back(found->second);
    record->run.results.push_back(std::move(result));
  }
  for (const std::size_t i : run_indices) record->run.cases.push_back(&record->manifest.cases[i]);
  return record;
}

}  // namespace valvemap::regress

#include "orifice/orifice_model_file.h"

#include <array>
#include <cmath>
#include <utility>

#include "base/json_document.h"

namespace valvemap {
namespace {

// A finite number at document[object][key], or a kBadInput error naming both.
Expected<double> ReadNumber(const nlohmann::ordered_json& document, const std::string& path, const char* object,
                            const char* key) {
  const auto parent = document.find(object);
  if (parent == document.end() || !parent->is_object()) {
    return BadInput(path + ": expected an object \"" + object + "\"");
  }
  const auto value = parent->find(key);
  if (value == parent->end() || !value->is_number() || !std::isfinite(value->get<double>())) {
    return BadInput(path + ": expected a finite number at \"" + object + "." + key + "\"");
  }
  return value->get<double>();
}

}  // namespace

std::string ToString(OrificeBranch branch) {
  switch (branch) {
    case OrificeBranch::kPositive:
      return "positive";
    case OrificeBranch::kNegative:
      return "negative";
    case OrificeBranch::kMirrored:
      return "mirrored";
  }
  VALVEMAP_CHECK(false);
  return {};
}

Expected<OrificeBranch> OrificeBranchFromString(const std::string& text) {
  for (const auto branch : {OrificeBranch::kPositive, OrificeBranch::kNegative, OrificeBranch::kMirrored}) {
    if (text == ToString(branch)) return branch;
  }
  return BadInput("expected branch positive, negative or mirrored, found \"" + text + "\"");
}

Expected<OrificeModelFile> ReadOrificeModel(const std::string& path) {
  auto document = ReadDocument(path, kOrificeModelKind, kOrificeModelVersion);
  if (!document) return std::unexpected(document.error());
  return OrificeModelFromDocument(std::move(*document), path);
}

Expected<OrificeModelFile> OrificeModelFromDocument(nlohmann::ordered_json document, const std::string& path) {
  OrificeModelFile file;
  for (std::size_t i = 0; i < kCoefficientNames.size(); ++i) {
    auto value = ReadNumber(document, path, "coefficients", kCoefficientNames[i]);
    if (!value) return std::unexpected(value.error());
    file.model.c[i] = *value;
  }
  const auto branch = document.find("branch");
  if (branch == document.end() || !branch->is_string()) {
    return BadInput(path + ": expected a string \"branch\" (positive, negative or mirrored)");
  }
  auto parsed = OrificeBranchFromString(branch->get<std::string>());
  if (!parsed) return BadInput(path + ": " + parsed.error().message);
  file.model.branch = *parsed;

  OrificeDomain& d = file.model.domain;
  const std::array<std::pair<const char*, double*>, 6> fields = {{
      {"x_min_m", &d.x_min_m},
      {"x_max_m", &d.x_max_m},
      {"dp_min_Pa", &d.dp_min_Pa},
      {"dp_max_Pa", &d.dp_max_Pa},
      {"q_min_m3_per_s", &d.q_min_m3_per_s},
      {"q_max_m3_per_s", &d.q_max_m3_per_s},
  }};
  for (const auto& [key, target] : fields) {
    auto value = ReadNumber(document, path, "domain", key);
    if (!value) return std::unexpected(value.error());
    *target = *value;
  }
  if (d.x_min_m > d.x_max_m || d.dp_min_Pa > d.dp_max_Pa || d.q_min_m3_per_s > d.q_max_m3_per_s) {
    return BadInput(path + ": expected domain minima <= maxima");
  }
  file.document = std::move(document);
  return file;
}

nlohmann::ordered_json CoefficientsJson(const std::array<double, 6>& c) {
  nlohmann::ordered_json coefficients;
  for (std::size_t i = 0; i < kCoefficientNames.size(); ++i) coefficients[kCoefficientNames[i]] = c[i];
  return coefficients;
}

nlohmann::ordered_json OrificeModelDocument(const ModifiedOrifice& model) {
  nlohmann::ordered_json document;
  document["schema"] = SchemaName(kOrificeModelKind, kOrificeModelVersion);
  document["equation"] = "modified turbulent orifice, thesis eq 3.8";
  document["coefficients"] = CoefficientsJson(model.c);
  document["branch"] = ToString(model.branch);
  const OrificeDomain& d = model.domain;
  document["domain"] = {{"x_min_m", d.x_min_m},
                        {"x_max_m", d.x_max_m},
                        {"dp_min_Pa", d.dp_min_Pa},
                        {"dp_max_Pa", d.dp_max_Pa},
                        {"q_min_m3_per_s", d.q_min_m3_per_s},
                        {"q_max_m3_per_s", d.q_max_m3_per_s}};
  return document;
}

Expected<std::optional<MeteringEdge>> ModelEdge(const OrificeModelFile& model, const std::string& path) {
  const auto edge = model.document.find("edge");
  if (edge == model.document.end() || !edge->is_object() || !edge->contains("name") || !(*edge)["name"].is_string()) {
    return std::nullopt;
  }
  Expected<MeteringEdge> parsed = MeteringEdgeFromString((*edge)["name"].get<std::string>());
  if (!parsed) return BadInput(path + ": edge: " + parsed.error().message);
  return *parsed;
}

Expected<std::optional<Eigen::Matrix<double, 6, 6>>> ModelCovariance(const OrificeModelFile& model,
                                                                     const std::string& path) {
  const auto found = model.document.find("covariance");
  if (found == model.document.end() || found->is_null()) return std::nullopt;
  const auto bad = [&path] {
    return BadInput(path + ": covariance: expected a symmetric 6 x 6 array of finite numbers (C1..C6, SI) or null");
  };
  if (!found->is_array() || found->size() != 6) return bad();
  Eigen::Matrix<double, 6, 6> covariance;
  for (int i = 0; i < 6; ++i) {
    const nlohmann::ordered_json& row = (*found)[static_cast<std::size_t>(i)];
    if (!row.is_array() || row.size() != 6) return bad();
    for (int k = 0; k < 6; ++k) {
      const nlohmann::ordered_json& value = row[static_cast<std::size_t>(k)];
      if (!value.is_number() || !std::isfinite(value.get<double>())) return bad();
      covariance(i, k) = value.get<double>();
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (covariance(i, i) < 0.0) return bad();
    for (int k = 0; k < i; ++k) {
      if (std::abs(covariance(i, k) - covariance(k, i)) > 1e-9 * std::sqrt(covariance(i, i) * covariance(k, k)))
        return bad();
    }
  }
  return covariance;
}

}  // namespace valvemap

// Reading the controller document and the valve-plant corners it is designed from: the half of
// controller_document.h that needs neither the fitters nor the stage documents' writers, so a
// reader alone (the fuzz harness in fuzz/) links without them.
#include <cmath>

#include "base/json_document.h"
#include "design/controller_document.h"

namespace valvemap {
namespace {

// `node[key]` as a non-empty array of finite numbers, else a kBadInput naming path and field.
Expected<std::vector<double>> NumberArray(const std::string& path, const nlohmann::ordered_json& node,
                                          const std::string& where, const std::string& key) {
  const std::string field = where.empty() ? key : where + "/" + key;
  if (!node.is_object() || !node.contains(key) || !node[key].is_array() || node[key].empty()) {
    return BadInput(path + ": " + field + ": expected a non-empty array of numbers");
  }
  std::vector<double> values;
  for (const auto& item : node[key]) {
    if (!item.is_number() || !std::isfinite(item.get<double>())) {
      return BadInput(path + ": " + field + ": expected finite numbers only");
    }
    values.push_back(item.get<double>());
  }
  return values;
}

Expected<double> Number(const std::string& path, const nlohmann::ordered_json& node, const std::string& where,
                        const std::string& key) {
  const std::string field = where.empty() ? key : where + "/" + key;
  if (!node.is_object() || !node.contains(key) || !node[key].is_number() || !std::isfinite(node[key].get<double>())) {
    return BadInput(path + ": " + field + ": expected a finite number");
  }
  return node[key].get<double>();
}

}  // namespace

Expected<std::vector<DesignCorner>> ReadDesignCorners(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, "valve-plant", 1);
  if (!document) return std::unexpected(document.error());
  return DesignCornersFromDocument(*document, path);
}

Expected<std::vector<DesignCorner>> DesignCornersFromDocument(const nlohmann::ordered_json& document,
                                                              const std::string& path) {
  if (!document.contains("corners") || !document["corners"].is_array() || document["corners"].empty()) {
    return BadInput(path + ": corners: expected a non-empty array of corner plants");
  }
  std::vector<DesignCorner> corners;
  const auto& items = document["corners"];
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string where = "corners/" + std::to_string(i);
    DesignCorner corner;
    corner.name = items[i].contains("name") && items[i]["name"].is_string() ? items[i]["name"].get<std::string>()
                                                                            : "corner " + std::to_string(i);
    Expected<std::vector<double>> numerator = NumberArray(path, items[i], where, "numerator");
    if (!numerator) return std::unexpected(numerator.error());
    Expected<std::vector<double>> denominator = NumberArray(path, items[i], where, "denominator");
    if (!denominator) return std::unexpected(denominator.error());
    corner.plant = {*numerator, *denominator};
    corners.push_back(std::move(corner));
  }
  return corners;
}

Expected<std::optional<double>> SpoolSlewRate_m_per_s(const nlohmann::ordered_json& plant_document,
                                                      const std::string& path, double voltage_limit_V) {
  const char* sections[] = {"primary", "main", "operating_range"};
  for (const char* section : sections) {
    if (!plant_document.contains(section)) return std::optional<double>{};
  }
  const auto& primary = plant_document["primary"];
  const auto& main = plant_document["main"];
  Expected<double> slope = Number(path, primary, "primary", "slope_per_V");
  if (!slope) return std::unexpected(slope.error());
  Expected<double> offset = Number(path, primary, "primary", "offset_Pa_per_V");
  if (!offset) return std::unexpected(offset.error());
  Expected<double> area = Number(path, main, "main", "pilot_area_m2");
  if (!area) return std::unexpected(area.error());
  Expected<double> damping = Number(path, main, "main", "beta_Ns_per_m");
  if (!damping) return std::unexpected(damping.error());
  Expected<double> supply = Number(path, plant_document["operating_range"], "operating_range", "supply_min_Pa");
  if (!supply) return std::unexpected(supply.error());
  // K_p(Ps) = a Ps + b [Pa/V] (eq 2.17), the pilot pressure per volt at full gain.
  const double speed = voltage_limit_V * (*slope * *supply + *offset) * *area / *damping;
  if (!(std::isfinite(speed) && speed > 0.0)) {
    return BadInput(path +
                    ": primary, main: expected a positive spool speed at the voltage limit (K_p(Ps) A_p / beta*)");
  }
  return std::optional<double>{speed};
}

Expected<ControllerParameters> ReadControllerParameters(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, kControllerKind, kControllerVersion);
  if (!document) return std::unexpected(document.error());
  return ControllerParametersFromDocument(*document, path);
}

Expected<ControllerParameters> ControllerParametersFromDocument(const nlohmann::ordered_json& document,
                                                                const std::string& path) {
  ControllerParameters p;
  const nlohmann::ordered_json empty = nlohmann::ordered_json::object();
  const auto& discrete = document.contains("discrete") ? document["discrete"] : empty;
  const auto& spool = document.contains("spool_loop") ? document["spool_loop"] : empty;
  const auto& model = document.contains("reference_model") ? document["reference_model"] : empty;
  Expected<double> period = Number(path, discrete, "discrete", "period_s");
  if (!period) return std::unexpected(period.error());
  p.period_s = *period;
  if (!discrete.contains("a") || !discrete["a"].is_array() || discrete["a"].size() != 2) {
    return BadInput(path + ": discrete/a: expected a 2x2 array of numbers");
  }
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& row = discrete["a"][i];
    if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number() ||
        !std::isfinite(row[0].get<double>()) || !std::isfinite(row[1].get<double>())) {
      return BadInput(path + ": discrete/a: expected a 2x2 array of numbers");
    }
    p.a[i][0] = row[0].get<double>();
    p.a[i][1] = row[1].get<double>();
  }
  Expected<std::vector<double>> b = NumberArray(path, discrete, "discrete", "b");
  if (!b) return std::unexpected(b.error());
  Expected<std::vector<double>> c = NumberArray(path, discrete, "discrete", "c");
  if (!c) return std::unexpected(c.error());
  if (b->size() != 2 || c->size() != 2) {
    return BadInput(path + ": discrete/b, discrete/c: expected 2 numbers each (second-order model)");
  }
  for (std::size_t i = 0; i < 2; ++i) {
    p.b[i] = (*b)[i];
    p.c[i] = (*c)[i];
  }
  const std::pair<const char*, double*> spool_fields[] = {{"proportional_V_per_m", &p.proportional_V_per_m},
                                                          {"integral_V_per_m_s", &p.integral_V_per_m_s},
                                                          {"voltage_min_V", &p.voltage_min_V},
                                                          {"voltage_max_V", &p.voltage_max_V}};
  for (const auto& [key, target] : spool_fields) {
    Expected<double> value = Number(path, spool, "spool_loop", key);
    if (!value) return std::unexpected(value.error());
    *target = *value;
  }
  if (spool.is_object() && spool.contains("slew_rate_m_per_s")) {
    Expected<double> slew = Number(path, spool, "spool_loop", "slew_rate_m_per_s");
    if (!slew) return std::unexpected(slew.error());
    if (!(*slew > 0.0)) return BadInput(path + ": spool_loop/slew_rate_m_per_s: expected a positive speed");
    p.slew_rate_m_per_s = *slew;
  }
  Expected<std::vector<double>> numerator = NumberArray(path, model, "reference_model", "numerator");
  if (!numerator) return std::unexpected(numerator.error());
  Expected<std::vector<double>> denominator = NumberArray(path, model, "reference_model", "denominator");
  if (!denominator) return std::unexpected(denominator.error());
  p.reference_numerator = *numerator;
  p.reference_denominator = *denominator;
  return p;
}

}  // namespace valvemap

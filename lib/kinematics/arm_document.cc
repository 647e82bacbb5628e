#include "kinematics/arm_document.h"

#include <cmath>

#include "base/json_document.h"

namespace valvemap {
namespace {

Expected<double> Number(const nlohmann::ordered_json& document, const std::string& path, const std::string& key,
                        bool positive) {
  if (!document.contains(key) || !document[key].is_number() || !std::isfinite(document[key].get<double>()) ||
      (positive && !(document[key].get<double>() > 0.0))) {
    return BadInput(path + ": " + key + ": expected a " + (positive ? "positive" : "finite") + " number");
  }
  return document[key].get<double>();
}

}  // namespace

Expected<ArmDocument> ReadArmDocument(const std::string& path) {
  Expected<nlohmann::ordered_json> document = ReadDocument(path, kArmKind, kArmVersion);
  if (!document) return std::unexpected(document.error());
  return ArmFromDocument(*document, path);
}

Expected<ArmDocument> ArmFromDocument(const nlohmann::ordered_json& document, const std::string& path) {
  ArmDocument arm;
  const std::pair<const char*, double*> positive[] = {{"l_bc_m", &arm.l_bc_m},
                                                      {"l_ac_m", &arm.l_ac_m},
                                                      {"lvdt_zero_m", &arm.lvdt_zero_m},
                                                      {"piston_area_m2", &arm.piston_area_m2}};
  for (const auto& [key, value] : positive) {
    Expected<double> read = Number(document, path, key, true);
    if (!read) return std::unexpected(read.error());
    *value = *read;
  }
  Expected<double> offset = Number(document, path, "angle_offset_rad", false);
  if (!offset) return std::unexpected(offset.error());
  arm.angle_offset_rad = *offset;
  const auto& range = document.contains("range_rad") ? document["range_rad"] : nlohmann::ordered_json();
  if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number() ||
      !std::isfinite(range[0].get<double>()) || !std::isfinite(range[1].get<double>()) ||
      !(range[0].get<double>() < range[1].get<double>())) {
    return BadInput(path + ": range_rad: expected [min, max] with min < max (rad)");
  }
  arm.theta_min_rad = range[0].get<double>();
  arm.theta_max_rad = range[1].get<double>();
  if (document.contains("rod_area_m2")) {
    Expected<double> rod = Number(document, path, "rod_area_m2", true);
    if (!rod) return std::unexpected(rod.error());
    arm.rod_area_m2 = *rod;
  }
  return arm;
}

}  // namespace valvemap

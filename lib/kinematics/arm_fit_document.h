// The body of the "valvemap/arm/1" document (fields: kinematics/arm_document.h) from a fit and
// the cylinder's piston areas; the caller puts schema and provenance in front.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "kinematics/arm_fit.h"

namespace valvemap {

struct ArmAreas {
  double piston_area_m2 = 0.0;  // blank side
  std::optional<double> rod_area_m2;
  std::string from;  // "--piston-area-m2" or "metadata"
};

nlohmann::ordered_json ArmFitBody(const ArmFit& fit, const ArmFitOptions& options, const ArmAreas& areas);

// "l_AC is the longer link" or "l_BC is the longer link", with why the data cannot say.
std::string LinkOrderText(LongerLink longer);

}  // namespace valvemap

// The identified arm as the controller needs it, read from a "valvemap/arm/1" document (sysid
// kinematics, kinematics/arm_fit_document.h writes it). Fields (SI, units in the names):
//   l_bc_m, l_ac_m, lvdt_zero_m, angle_offset_rad   the fitted geometry (eqs 4.2, 4.11): always
//                      the least-squares values, which together reproduce l_AB(theta)
//   standard_errors {same names: number, or null where the data do not determine it}
//   ci95 {same names: [low, high] or null}, undetermined [names], determined_fraction
//   link_order        which of l_BC, l_AC is the longer (the data cannot tell: eq 4.11 is symmetric)
//   weakest_combination {direction, rms_change_rad}; uncertainty {method, identifiable,
//                      singular_values, weakest_direction, samples, variance_inflation,
//                      effective_samples, dof}
//   range_rad [min, max], range_from ("recordings" | "--range-deg")
//   piston_area_m2 (blank side), [rod_area_m2], piston_area_from
//   fit {angle_rms_rad, velocity_fit_pct, velocity_rms_m_per_s, samples, converged, runs[] {file,
//        samples, velocity_fit_pct}}
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/error.h"

namespace valvemap {

inline constexpr const char* kArmKind = "arm";
inline constexpr int kArmVersion = 1;

struct ArmDocument {
  double l_bc_m = 0.0;
  double l_ac_m = 0.0;
  double lvdt_zero_m = 0.0;
  double angle_offset_rad = 0.0;  // theta - theta* (eq 4.2)
  double theta_min_rad = 0.0;
  double theta_max_rad = 0.0;
  double piston_area_m2 = 0.0;  // blank side: the flow the controller meters (Sec. 5.2)
  std::optional<double> rod_area_m2;
};

// Reads the document at `path`. kBadInput "path: field: expected ..." for a missing or
// non-finite field, lengths or area that are not positive, or an empty range.
Expected<ArmDocument> ReadArmDocument(const std::string& path);
Expected<ArmDocument> ArmFromDocument(const nlohmann::ordered_json& document, const std::string& path);

}  // namespace valvemap

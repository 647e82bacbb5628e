// Parameter structs for the runtime tests and benchmarks, built from the toolkit's own models
// (lib/orifice thesis coefficients, lib/kinematics geometry) so that the C runtime is checked
// against the C++ model of truth.
#pragma once

#include <cmath>

#include "kinematics/arm_kinematics.h"
#include "orifice/modified_orifice.h"
#include "orifice/thesis_coefficients.h"
#include "runtime/runtime.h"

namespace valvemap::testing {

// vm_real's unit round-off: tolerances below scale with it so one suite serves double and float.
inline constexpr double kRealEpsilon = static_cast<double>(VM_REAL_EPSILON);
inline constexpr bool kRealIsDouble = sizeof(vm_real) == sizeof(double);

// The thesis's optimised large-flow map (Sec. 3.2.3, 0..6e-4 m^3/s) on 0..4 mm of spool
// (saturation, Sec. 2.2.3) and 0.2..10 MPa: the domain of the dense-grid checks.
inline ModifiedOrifice ThesisOrifice() {
  ModifiedOrifice model;
  model.c = thesis::kOptimizedCoefficients;
  model.domain = {.x_min_m = 0.2e-3,
                  .x_max_m = thesis::kSpoolSaturation_m,
                  .dp_min_Pa = 0.2e6,
                  .dp_max_Pa = 10e6,
                  .q_min_m3_per_s = 0.0,
                  .q_max_m3_per_s = 6e-4};
  return model;
}

inline vm_valve_map RuntimeMap(const ModifiedOrifice& model) {
  vm_valve_map map{};
  for (int i = 0; i < 6; ++i) map.c[i] = static_cast<vm_real>(model.c[i]);
  map.spool_min_m = 0;
  map.spool_max_m = static_cast<vm_real>(model.domain.x_max_m);
  map.domain = {static_cast<vm_real>(model.domain.x_min_m),        static_cast<vm_real>(model.domain.x_max_m),
                static_cast<vm_real>(model.domain.dp_min_Pa),      static_cast<vm_real>(model.domain.dp_max_Pa),
                static_cast<vm_real>(model.domain.q_min_m3_per_s), static_cast<vm_real>(model.domain.q_max_m3_per_s)};
  return map;
}

// An arm of the laboratory robot's proportions (the thesis prints no lengths, Ch. 4), range
// -18.5..28.75 deg (Sec. 4), a 50.8 mm (2 in) bore.
inline ArmGeometry TestArmGeometry() {
  return {.l_ca_m = 0.35,
          .l_dc_m = 0.6,
          .l_bd_m = 0.05,
          .theta_min_rad = -18.5 * M_PI / 180.0,
          .theta_max_rad = 28.75 * M_PI / 180.0};
}

inline vm_arm RuntimeArm(const ArmGeometry& g, double piston_area_m2) {
  vm_arm arm{};
  arm.l_bc_m = static_cast<vm_real>(CombinedLinkLength<double>(g));
  arm.l_ac_m = static_cast<vm_real>(g.l_ca_m);
  arm.theta_offset_rad = static_cast<vm_real>(std::atan(g.l_bd_m / g.l_dc_m));
  arm.theta_min_rad = static_cast<vm_real>(g.theta_min_rad);
  arm.theta_max_rad = static_cast<vm_real>(g.theta_max_rad);
  arm.piston_area_m2 = static_cast<vm_real>(piston_area_m2);
  return arm;
}

inline constexpr double kTestPistonArea_m2 = M_PI * 0.0254 * 0.0254;  // 2 in bore

}  // namespace valvemap::testing

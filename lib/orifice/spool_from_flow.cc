#include "orifice/spool_from_flow.h"

#include <cmath>
#include <utility>
#include <vector>

#include "runtime/valve_map.h"

namespace valvemap {

Expected<SpoolFromFlow> SolveSpoolFromFlow(const ModifiedOrifice& model, double q_m3_per_s, double dp_Pa) {
  if (!std::isfinite(q_m3_per_s) || q_m3_per_s < 0.0) {
    return BadInput("expected a desired flow >= 0 m^3/s, got " + std::to_string(q_m3_per_s));
  }
  if (!std::isfinite(dp_Pa) || dp_Pa <= 0.0) {
    return BadInput("expected a pressure drop > 0 Pa, got " + std::to_string(dp_Pa));
  }
  vm_valve_map map{};
  for (int i = 0; i < 6; ++i) map.c[i] = model.c[i];
  map.spool_min_m = 0.0;
  map.spool_max_m = model.domain.x_max_m;
  const OrificeDomain& d = model.domain;
  map.domain = {d.x_min_m, d.x_max_m, d.dp_min_Pa, d.dp_max_Pa, d.q_min_m3_per_s, d.q_max_m3_per_s};
  SpoolFromFlow result;
  vm_real x = 0.0;
  result.status = vm_spool_from_flow(&map, q_m3_per_s, dp_Pa, &x, &result.iterations);
  if (result.status & VM_STATUS_INVALID_ARGUMENT) {
    return BadInput("the model is not a valid runtime map (non-finite or unordered domain)");
  }
  result.x_m = x;
  result.spool_m = model.branch == OrificeBranch::kNegative ? -x : x;
  result.q_check_m3_per_s = model.Flow(result.x_m, dp_Pa);
  const std::vector<std::pair<std::int32_t, const char*>> names = {{VM_STATUS_NONFINITE_INPUT, "nonfinite_input"},
                                                                   {VM_STATUS_DP_NONPOSITIVE, "dp_nonpositive"},
                                                                   {VM_STATUS_OUT_OF_ZONE, "out_of_zone"},
                                                                   {VM_STATUS_CLAMPED, "clamped"},
                                                                   {VM_STATUS_SATURATED, "saturated"},
                                                                   {VM_STATUS_NOT_CONVERGED, "not_converged"}};
  for (const auto& [flag, name] : names) {
    if (result.status & flag) result.flags += (result.flags.empty() ? "" : ", ") + std::string(name);
  }
  return result;
}

}  // namespace valvemap

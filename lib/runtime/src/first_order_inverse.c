/* The thesis's first-order inverse-map solver (Sec. 5.3, eqs 5.5-5.9). */
#include "runtime/first_order_inverse.h"

vm_status vm_first_order_inverse_step(const vm_valve_map* map, const vm_first_order_inverse_params* params,
                                      vm_first_order_inverse_state* state, vm_real q_m3_per_s, vm_real dp_Pa,
                                      vm_real* x_m) {
  vm_status status = VM_OK;
  vm_real x, q_now, next;
  if (x_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *x_m = 0;
  if (state == 0 || params == 0 || vm_valve_map_check(map) != VM_OK || !(params->gain_Pa05_per_m2 > 0) ||
      !(params->period_s > 0) || !vm_is_finite(params->gain_Pa05_per_m2) || !vm_is_finite(params->period_s)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  /* A corrupted state is brought back into range rather than propagated. */
  x = vm_clamp(state->x_m, map->spool_min_m, map->spool_max_m);
  *x_m = x;
  if (!vm_is_finite(q_m3_per_s) || !vm_is_finite(dp_Pa)) return VM_STATUS_NONFINITE_INPUT;
  if (!(dp_Pa > 0)) return VM_STATUS_DP_NONPOSITIVE;
  /* K(x) x sqrt(dP) is the flow at the current solution, so the loop error of eq 5.8 is
   * (q - Q(x, dP)) / sqrt(dP). */
  status = vm_flow_from_spool(map, x, dp_Pa, &q_now) & ~VM_STATUS_OUT_OF_ZONE;
  if (dp_Pa > map->domain.dp_max_Pa) dp_Pa = map->domain.dp_max_Pa;
  next = x + params->gain_Pa05_per_m2 * params->period_s * (q_m3_per_s - q_now) / VM_SQRT(dp_Pa);
  if (!(next >= map->spool_min_m && next <= map->spool_max_m)) {
    next = vm_clamp(next, map->spool_min_m, map->spool_max_m);
    status |= VM_STATUS_CLAMPED;
  }
  state->x_m = next;
  *x_m = next;
  return status;
}

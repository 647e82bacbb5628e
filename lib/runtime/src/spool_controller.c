/* Model-reference spool position controller, thesis Fig. 2.30. */
#include "runtime/spool_controller.h"

static int vm_spool_controller_usable(const vm_spool_controller* p) {
  return vm_is_finite(p->a[0][0]) && vm_is_finite(p->a[0][1]) && vm_is_finite(p->a[1][0]) && vm_is_finite(p->a[1][1]) &&
         vm_is_finite(p->b[0]) && vm_is_finite(p->b[1]) && vm_is_finite(p->c[0]) && vm_is_finite(p->c[1]) &&
         vm_is_finite(p->proportional_V_per_m) && vm_is_finite(p->integral_V_per_m_s) && vm_is_finite(p->period_s) &&
         vm_is_finite(p->voltage_min_V) && vm_is_finite(p->voltage_max_V) && vm_is_finite(p->command_limit_m) &&
         p->voltage_min_V <= p->voltage_max_V && p->period_s > 0 && p->command_limit_m >= 0;
}

vm_status vm_spool_controller_step(const vm_spool_controller* params, vm_spool_controller_state* state,
                                   vm_real command_m, vm_real measured_m, vm_real* voltage_V, vm_real* reference_m) {
  vm_status status = VM_OK;
  vm_real reference, error, u, z0, z1;
  if (reference_m != 0) *reference_m = 0;
  if (voltage_V == 0) return VM_STATUS_INVALID_ARGUMENT;
  *voltage_V = 0;
  if (params == 0 || state == 0 || !vm_spool_controller_usable(params)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  /* The voltage nearest to 0 V inside the limits is the safe output. */
  *voltage_V = vm_clamp(0, params->voltage_min_V, params->voltage_max_V);
  if (!vm_is_finite(state->z[0]) || !vm_is_finite(state->z[1]) || !vm_is_finite(state->integral_V)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  reference = params->c[0] * state->z[0] + params->c[1] * state->z[1];
  if (reference_m != 0) *reference_m = reference;
  if (!vm_is_finite(command_m) || !vm_is_finite(measured_m)) return VM_STATUS_NONFINITE_INPUT;
  if (command_m > params->command_limit_m || command_m < -params->command_limit_m) {
    command_m = vm_clamp(command_m, -params->command_limit_m, params->command_limit_m);
    status |= VM_STATUS_CLAMPED;
  }
  error = reference - measured_m;
  u = params->proportional_V_per_m * error + state->integral_V;
  z0 = params->a[0][0] * state->z[0] + params->a[0][1] * state->z[1] + params->b[0] * command_m;
  z1 = params->a[1][0] * state->z[0] + params->a[1][1] * state->z[1] + params->b[1] * command_m;
  if (!vm_is_finite(u) || !vm_is_finite(z0) || !vm_is_finite(z1)) {
    return status | VM_STATUS_INVALID_ARGUMENT;
  }
  if (u > params->voltage_max_V || u < params->voltage_min_V) {
    status |= VM_STATUS_SATURATED;
  }
  /* Conditional integration: no integration that would push further into saturation. */
  if (!((u >= params->voltage_max_V && error > 0) || (u <= params->voltage_min_V && error < 0))) {
    /* ... and never beyond what the output can use. */
    state->integral_V = vm_clamp(state->integral_V + params->integral_V_per_m_s * params->period_s * error,
                                 params->voltage_min_V, params->voltage_max_V);
  }
  state->z[0] = z0;
  state->z[1] = z1;
  *voltage_V = vm_clamp(u, params->voltage_min_V, params->voltage_max_V);
  return status;
}

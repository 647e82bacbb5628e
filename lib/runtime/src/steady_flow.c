/* Steadiness gate of the online map update (runtime/steady_flow.h). */
#include "runtime/steady_flow.h"

/* 1 when |value - mean| <= tolerance |mean| and the mean is not zero. */
static int vm_near_mean(vm_real value, vm_real mean, vm_real tolerance) {
  const vm_real deviation = value - mean;
  const vm_real allowed = tolerance * (mean < 0 ? -mean : mean);
  return mean != 0 && deviation <= allowed && -deviation <= allowed;
}

int32_t vm_steady_flow_step(const vm_steady_flow_gate* gate, vm_steady_flow_state* state, vm_real x_m,
                            vm_real q_m3_per_s, vm_real period_s) {
  vm_real weight;
  if (gate == 0 || state == 0) return 0;
  if (!vm_is_finite(gate->window_s) || !(gate->window_s > 0) || !vm_is_finite(gate->tolerance) ||
      !(gate->tolerance > 0) || !(gate->tolerance < 1) || !vm_is_finite(period_s) || !(period_s > 0)) {
    return 0;
  }
  if (!vm_is_finite(x_m) || !vm_is_finite(q_m3_per_s) || !vm_is_finite(state->x_mean_m) ||
      !vm_is_finite(state->q_mean_m3_per_s) || !vm_is_finite(state->held_s)) {
    state->x_mean_m = 0;
    state->q_mean_m3_per_s = 0;
    state->held_s = 0;
    return 0;
  }
  /* A first sample (or one after a reset) starts the means where the signals are. */
  if (state->x_mean_m == 0 && state->q_mean_m3_per_s == 0) {
    state->x_mean_m = x_m;
    state->q_mean_m3_per_s = q_m3_per_s;
  }
  if (vm_near_mean(x_m, state->x_mean_m, gate->tolerance) &&
      vm_near_mean(q_m3_per_s, state->q_mean_m3_per_s, gate->tolerance)) {
    /* Capped: the count only has to reach window_s, and a bounded value never overflows. */
    state->held_s = state->held_s + period_s < gate->window_s ? state->held_s + period_s : gate->window_s;
  } else {
    state->held_s = 0;
  }
  weight = period_s < gate->window_s ? period_s / gate->window_s : 1;
  state->x_mean_m += weight * (x_m - state->x_mean_m);
  state->q_mean_m3_per_s += weight * (q_m3_per_s - state->q_mean_m3_per_s);
  return state->held_s >= gate->window_s;
}

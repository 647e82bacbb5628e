/* The thesis's inverse map (Sec. 5.3, Fig. 5.3): a first-order loop whose equilibrium is the
 * solution of eq 5.4, integrated once per control period with the rectangular rule (eq 5.9):
 *
 *   x_{k+1} = x_k + K_s dT (q / sqrt(dP) - K(x_k, dP) x_k)          (eqs 5.5, 5.9)
 *
 * Kept for fidelity with the thesis (K_s = 1.18e6 Pa^0.5/m^2, dT = 1 ms, converges in ~12
 * periods in the low-K case); vm_spool_from_flow converges within one call. */
#ifndef VM_RUNTIME_FIRST_ORDER_INVERSE_H
#define VM_RUNTIME_FIRST_ORDER_INVERSE_H

#include "runtime/types.h"
#include "runtime/valve_map.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vm_first_order_inverse_params {
  vm_real gain_Pa05_per_m2; /* K_s of eq 5.5 (Pa^0.5/m^2), > 0 */
  vm_real period_s;         /* dT (s), > 0 */
} vm_first_order_inverse_params;

/* Caller-owned state: the current solution. Start it at map->spool_min_m. */
typedef struct vm_first_order_inverse_state {
  vm_real x_m;
} vm_first_order_inverse_state;

/* One integration step (one control period).
 *   q_m3_per_s, dp_Pa  desired flow (m^3/s) and measured drop (Pa) this period
 *   x_m                out: the updated solution (m), kept inside [spool_min_m, spool_max_m]
 *                      (VM_STATUS_CLAMPED when the step had to be limited)
 * dP <= 0 or NaN inputs leave the state unchanged (VM_STATUS_DP_NONPOSITIVE /
 * VM_STATUS_NONFINITE_INPUT); the loop is stable while K_s dT K(x, dP) < 2. */
vm_status vm_first_order_inverse_step(const vm_valve_map* map, const vm_first_order_inverse_params* params,
                                      vm_first_order_inverse_state* state, vm_real q_m3_per_s, vm_real dp_Pa,
                                      vm_real* x_m);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_FIRST_ORDER_INVERSE_H */

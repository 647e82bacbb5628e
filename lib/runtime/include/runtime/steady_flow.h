/* Steadiness gate of the online map update (runtime/map_update.h): a measured point (x, Q) is
 * used only while the spool opening and the flow estimate (cylinder velocity x piston area)
 * have both held still, so that the flow the cylinder shows is the flow the valve passes at
 * that opening (no spool or pressure transient between them).
 *
 * Each period the running means of x and Q move towards the new values with the time constant
 * window_s (exponential smoothing, weight period_s / window_s); the point counts as steady when
 * both values have stayed within tolerance x |running mean| of their means for window_s in a
 * row. Caller-owned state, no heap, bounded time; NaN or inf inputs reset the gate. */
#ifndef VM_RUNTIME_STEADY_FLOW_H
#define VM_RUNTIME_STEADY_FLOW_H

#include "runtime/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Immutable parameters (valvemap export --adapt writes them into the generated header). */
typedef struct vm_steady_flow_gate {
  vm_real window_s;  /* how long x and Q must have held (s), > 0 */
  vm_real tolerance; /* largest deviation from the running means, as a fraction, in (0, 1) */
} vm_steady_flow_gate;

/* Caller-owned state; zero-initialise it (the gate then starts closed). */
typedef struct vm_steady_flow_state {
  vm_real x_mean_m;
  vm_real q_mean_m3_per_s;
  vm_real held_s; /* how long both have stayed within the tolerance (s) */
} vm_steady_flow_state;

/* One period: opening x_m (m), flow estimate q_m3_per_s (m^3/s), period_s (s, > 0).
 * Returns 1 when steady (pass it as vm_map_update_step's `steady`), else 0; 0 also for a NULL
 * pointer, an unusable gate (window_s or tolerance out of range) or a non-finite input (which
 * resets the state). */
int32_t vm_steady_flow_step(const vm_steady_flow_gate* gate, vm_steady_flow_state* state, vm_real x_m,
                            vm_real q_m3_per_s, vm_real period_s);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_STEADY_FLOW_H */

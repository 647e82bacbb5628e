/* Model-reference spool position controller (thesis Sec. 2.3, Fig. 2.30; explicit model
 * reference after Landau). The command passes through a discrete reference model (the reduced
 * closed loop of eq 2.39, discretised exactly with a zero-order hold by `sysid design`); the
 * voltage is a proportional (optionally integral) correction of the measured spool position
 * towards the model's output, limited to the primary stage's linear range (+-3 V, Sec. 2.2.1):
 *
 *   x_ref(k) = C z(k),  e(k) = x_ref(k) - x(k),  u(k) = sat(P e(k) + I(k))
 *   I(k+1) = I(k) + K_i T e(k)  (not while u is saturated in the direction of e: anti-windup)
 *   z(k+1) = A z(k) + B r(k)
 *
 * z is the state of whatever 2-state realisation the parameters hold; `valvemap export` writes
 * the controllable canonical form of `sysid design` (x_ref = c[1] z[1]). One call per period T. */
#ifndef VM_RUNTIME_SPOOL_CONTROLLER_H
#define VM_RUNTIME_SPOOL_CONTROLLER_H

#include "runtime/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vm_spool_controller {
  vm_real a[2][2]; /* A of the discrete reference model (row-major, 1) */
  vm_real b[2];    /* B (per m of command) */
  vm_real c[2];    /* C (output x_ref = c . z, m) */
  vm_real proportional_V_per_m;
  vm_real integral_V_per_m_s; /* 0: no integral action */
  vm_real period_s;           /* T (s) */
  vm_real voltage_min_V;
  vm_real voltage_max_V;
  vm_real command_limit_m; /* |r| is limited to this (m): the spool's travel */
} vm_spool_controller;

/* Caller-owned state; zero-initialise it (spool at rest at 0). */
typedef struct vm_spool_controller_state {
  vm_real z[2];
  vm_real integral_V;
} vm_spool_controller_state;

/* One control period.
 *   command_m   desired spool position r(k) (m), limited to +-command_limit_m (VM_STATUS_CLAMPED)
 *   measured_m  measured spool position x(k) (m)
 *   voltage_V   out: valve command (V), inside [voltage_min_V, voltage_max_V]
 *               (VM_STATUS_SATURATED when limited)
 *   reference_m out (may be NULL): x_ref(k) (m)
 * NaN/inf inputs: 0 V (inside the limits: nearest to 0), state unchanged, VM_STATUS_NONFINITE_INPUT.
 * An unusable parameter struct (non-finite, min > max): 0 V and VM_STATUS_INVALID_ARGUMENT. */
vm_status vm_spool_controller_step(const vm_spool_controller* params, vm_spool_controller_state* state,
                                   vm_real command_m, vm_real measured_m, vm_real* voltage_V, vm_real* reference_m);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_SPOOL_CONTROLLER_H */

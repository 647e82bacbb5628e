/* The valve map of one metering edge: the modified turbulent orifice equation (thesis eq 3.8)
 * and its inverse, spool position from a desired flow at a measured pressure drop (eq 5.4).
 *
 *   Q = K(x, dP) x sqrt(dP),  K = m(x) dP + b(x),  m = C1 + C2 e^{C3 x},  b = C4 + C5 e^{C6 x}
 *
 * x is the opening of the edge (>= 0, m), dP the pressure drop across it (Pa), Q the flow (m^3/s).
 * The C++ model of truth is lib/orifice/modified_orifice.h; golden vectors hold this one to it. */
#ifndef VM_RUNTIME_VALVE_MAP_H
#define VM_RUNTIME_VALVE_MAP_H

#include "runtime/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The rectangle of data a map was fitted to; outside it results are flagged VM_STATUS_OUT_OF_ZONE. */
typedef struct vm_map_domain {
  vm_real x_min_m;
  vm_real x_max_m;
  vm_real dp_min_Pa;
  vm_real dp_max_Pa;
  vm_real q_min_m3_per_s;
  vm_real q_max_m3_per_s;
} vm_map_domain;

/* Immutable map parameters (the generated header holds them as static const).
 * Invariants (checked, else VM_STATUS_INVALID_ARGUMENT): all values finite,
 * 0 <= spool_min_m < spool_max_m, domain.dp_max_Pa > 0, and Q increasing in x on
 * [spool_min_m, spool_max_m] for every dP in the domain (valvemap export verifies this and cuts
 * spool_max_m at the end of the monotone branch). */
typedef struct vm_valve_map {
  vm_real c[6];        /* C1..C6 of eq 3.8: C1, C2 m^2/(s Pa^1.5); C3, C6 1/m; C4, C5 m^2/(s Pa^0.5) */
  vm_real spool_min_m; /* the inverse never returns an opening below this (m), normally 0 */
  vm_real spool_max_m; /* ... nor above this (m): saturation or end of the monotone branch */
  vm_map_domain domain;
} vm_valve_map;

/* Worst-case number of iterations of vm_spool_from_flow (Newton steps and bisections together).
 * Bisection alone would shrink a 4 mm bracket below 1e-18 m in 52 steps; Newton needs 3-6
 * inside the data domain (runtime/test/valve_map_test.cc measures and pins the count). */
#define VM_INVERSE_MAX_ITERATIONS 64

/* Flow through the edge, eq 3.8.
 *   map        parameters (not NULL)
 *   x_m        opening (m); clamped to [0, map->spool_max_m] (VM_STATUS_CLAMPED)
 *   dp_Pa      pressure drop (Pa); <= 0 gives Q = 0 and VM_STATUS_DP_NONPOSITIVE; above
 *              domain.dp_max_Pa it is clamped there (VM_STATUS_CLAMPED | VM_STATUS_OUT_OF_ZONE)
 *   q_m3_per_s out: flow (m^3/s), >= 0 and finite; 0 on any error
 * Outside the data domain the value is the model's extrapolation, flagged VM_STATUS_OUT_OF_ZONE. */
vm_status vm_flow_from_spool(const vm_valve_map* map, vm_real x_m, vm_real dp_Pa, vm_real* q_m3_per_s);

/* Inverse map, eq 5.4: the opening x in [spool_min_m, spool_max_m] with Q(x, dP) = q.
 * A safeguarded Newton iteration on h(x) = K(x, dP) x - q / sqrt(dP), kept inside a bracket
 * [lo, hi] with h(lo) <= 0 <= h(hi) that every step shrinks; a Newton step leaving the bracket
 * is replaced by bisection. Stops when the step is below 4 unit round-offs of x, or after
 * VM_INVERSE_MAX_ITERATIONS (VM_STATUS_NOT_CONVERGED, result still inside the bracket).
 *   map        parameters (not NULL)
 *   q_m3_per_s desired flow (m^3/s), >= 0; q < 0 gives spool_min_m and VM_STATUS_CLAMPED; q = 0
 *              the opening start: spool_min_m where the map passes flow there, else the zero of
 *              K(x, dP) in the branch (where the map starts to pass flow)
 *   dp_Pa      measured pressure drop (Pa); <= 0 gives spool_min_m and VM_STATUS_DP_NONPOSITIVE
 *   x_m        out: opening (m), always finite and inside [spool_min_m, spool_max_m];
 *              spool_max_m with VM_STATUS_CLAMPED when q exceeds Q(spool_max_m, dP)
 *   iterations out (may be NULL): iterations used, 0..VM_INVERSE_MAX_ITERATIONS
 * Flags VM_STATUS_OUT_OF_ZONE when (x, dP, q) lies outside map->domain. NaN in: spool_min_m and
 * VM_STATUS_NONFINITE_INPUT. */
vm_status vm_spool_from_flow(const vm_valve_map* map, vm_real q_m3_per_s, vm_real dp_Pa, vm_real* x_m,
                             int32_t* iterations);

/* Validates map (finite values, ordered ranges). VM_OK or VM_STATUS_INVALID_ARGUMENT. */
vm_status vm_valve_map_check(const vm_valve_map* map);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_VALVE_MAP_H */

/* Online adaptation of a valve map (thesis future work 3: the coefficients drift with wear,
 * leakage and oil temperature; re-fit them on the machine).
 *
 * With the exponents C3, C6 held at the exported values, eq 3.8 is linear in C1, C2, C4, C5:
 *   Q = C1 x dP^1.5 + C2 x e^{C3 x} dP^1.5 + C4 x dP^0.5 + C5 x e^{C6 x} dP^0.5,
 * so recursive least squares with exponential forgetting re-fits them from measured flows
 * (the cylinder velocity x piston area, the route of valvemap fit --flow-from-displacement).
 * The unknowns are the ratios theta_i = C_i / C_i(exported) and each regressor is its term's flow
 * at the exported map over q_scale, so every number is O(1) and single precision suffices:
 *   phi_i = C_i(exported) term_i(x, dP) / q_scale,  q / q_scale = phi . theta + noise.
 * Safeguards:
 *   - an update is taken only where the map was fitted and validated: the operating point in the
 *     zone (vm_in_zone, when a zone is given) and in the map's data domain, and the caller's flow
 *     estimate steady (`steady`, e.g. the velocity window's residual below its noise);
 *   - the covariance P is kept symmetric and its trace at most config.covariance_max (no wind-up
 *     while the data do not excite every direction: forgetting would grow P without bound);
 *   - a common drift (config.common_drift, a random walk of all four ratios together, Kalman
 *     process noise q 1 1'): a flow law that drifts with erosion or oil temperature scales every
 *     term of eq 3.8 alike, and along 1 the regressor is the map's own flow, phi . 1 = Q / q_scale,
 *     well determined at every operating point. The individual directions are not: a fitted map's
 *     terms can nearly cancel (C4 > 0 > C5, b = C4 + C5 e^{C6 x} small), and one operating point
 *     moves them far apart. So with forgetting 1, a small covariance_initial and common_drift > 0
 *     the update tracks the flow gain at any operating point and the shape only slowly;
 *   - each theta_i stays within 1 +- config.bound (the adapted map never strays further than
 *     that from the exported one);
 *   - the adapted map must be increasing in x over [spool_min_m, spool_max_m] at both ends of
 *     the domain's pressure drop (dQ/dx is linear in dP, so both ends suffice at each x; x on a
 *     grid of VM_MAP_UPDATE_GRID openings): a candidate that is not is refused, the last good map
 *     is kept and VM_STATUS_MAP_HELD is set.
 * Cost per accepted update: two exponentials and about 120 flops; no heap, no stdio, bounded
 * loops. Every input is total: NaN, inf or out-of-range values change nothing and are flagged. */
#ifndef VM_RUNTIME_MAP_UPDATE_H
#define VM_RUNTIME_MAP_UPDATE_H

#include "runtime/types.h"
#include "runtime/valve_map.h"
#include "runtime/zone.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VM_MAP_UPDATE_PARAMETERS 4 /* C1, C2, C4, C5 */
#define VM_MAP_UPDATE_GRID 16      /* openings of the monotonicity check */

/* An update was refused because the adapted map would not be increasing in x; the map kept is
 * the last good one. */
#define VM_STATUS_MAP_HELD 128
/* No update: the operating point is outside the zone or the domain, or the flow is not steady. */
#define VM_STATUS_NOT_UPDATED 256

typedef struct vm_map_update_config {
  vm_real forgetting;         /* lambda in (0, 1]; memory of about 1 / (1 - lambda) updates */
  vm_real bound;              /* largest relative excursion of C1, C2, C4, C5, in (0, 1) (0.2: 20 %) */
  vm_real covariance_initial; /* P0 = this x I (scaled parameters), > 0 */
  vm_real covariance_max;     /* bound on trace(P), >= 4 covariance_initial */
  vm_real common_drift;       /* >= 0: P += common_drift 1 1' per accepted update (below); 0: none */
} vm_map_update_config;

/* Caller-owned state; vm_map_update_init fills every field. */
typedef struct vm_map_update_state {
  vm_valve_map exported; /* the map the adaptation starts from and is bounded by */
  vm_valve_map map;      /* the last good adapted map (vm_map_update_map) */
  vm_map_update_config config;
  vm_real theta[VM_MAP_UPDATE_PARAMETERS]; /* C1, C2, C4, C5 over their exported values */
  vm_real p[VM_MAP_UPDATE_PARAMETERS][VM_MAP_UPDATE_PARAMETERS];
  vm_real q_scale_m3_per_s;             /* the domain's largest flow (m^3/s) */
  vm_real grid_x_m[VM_MAP_UPDATE_GRID]; /* openings of the monotonicity check (m) */
  vm_real grid_e3[VM_MAP_UPDATE_GRID];  /* e^{C3 x} there */
  vm_real grid_e6[VM_MAP_UPDATE_GRID];  /* e^{C6 x} there */
  uint32_t updates;                     /* accepted updates */
} vm_map_update_state;

/* Starts from `map` (a valid exported map: finite, 0 <= spool_min_m < spool_max_m, domain with
 * dp_max_Pa > dp_min_Pa > 0 and q_max_m3_per_s > 0, none of C1, C2, C4, C5 zero) with `config`.
 * VM_STATUS_INVALID_ARGUMENT otherwise, and the state is then not usable. */
vm_status vm_map_update_init(vm_map_update_state* state, const vm_valve_map* map, const vm_map_update_config* config);

/* One measurement: opening x_m (m), pressure drop dp_Pa (Pa), measured flow q_m3_per_s (m^3/s),
 * `steady` nonzero when the caller's flow estimate is steady; `zone` may be NULL (domain only).
 * VM_OK when the map was updated; VM_STATUS_NOT_UPDATED (with VM_STATUS_OUT_OF_ZONE or
 * VM_STATUS_NONFINITE_INPUT saying why) when the point was not used; VM_STATUS_MAP_HELD when
 * the candidate was refused; VM_STATUS_CLAMPED when a coefficient reached its bound. */
vm_status vm_map_update_step(vm_map_update_state* state, const vm_zone* zone, vm_real x_m, vm_real dp_Pa,
                             vm_real q_m3_per_s, int32_t steady);

/* The adapted map (always a valid map: the exported one until an update is accepted). */
const vm_valve_map* vm_map_update_map(const vm_map_update_state* state);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_MAP_UPDATE_H */

/* Zone of confidence check (thesis Sec. 3.3): is the operating point (dP, Q) inside the region
 * where the valve map was validated (within 10 % RSRE, eq 3.15)? The zone comes from
 * `valvemap zone` (schema valvemap/zone/1) as boundary polygons and the largest axis-aligned
 * rectangle inside the zone; `valvemap export` copies both into the generated header. */
#ifndef VM_RUNTIME_ZONE_H
#define VM_RUNTIME_ZONE_H

#include "runtime/types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VM_ZONE_MAX_RINGS 8
#define VM_ZONE_MAX_VERTICES 256

/* Immutable zone. Rings are closed implicitly (last vertex joins the first); vertices of ring i
 * are [ring_start[i], ring_start[i] + ring_count[i]) in dp_Pa/q_m3_per_s. Insideness is the
 * even-odd rule over all rings, so a ring inside another is a hole. */
typedef struct vm_zone {
  int32_t empty;      /* 1: nothing is in the zone */
  int32_t ring_total; /* number of rings used, 0..VM_ZONE_MAX_RINGS (0: rectangle only) */
  int32_t ring_start[VM_ZONE_MAX_RINGS];
  int32_t ring_count[VM_ZONE_MAX_RINGS];
  vm_real dp_Pa[VM_ZONE_MAX_VERTICES];      /* pressure drop of each vertex (Pa) */
  vm_real q_m3_per_s[VM_ZONE_MAX_VERTICES]; /* flow of each vertex (m^3/s) */
  vm_real rect_dp_min_Pa;                   /* largest rectangle inside the zone */
  vm_real rect_dp_max_Pa;
  vm_real rect_q_min_m3_per_s;
  vm_real rect_q_max_m3_per_s;
} vm_zone;

/* 1 when (dp_Pa, q_m3_per_s) lies inside the rectangle (bounds included), else 0 (also for an
 * empty zone, NULL zone or NaN inputs). */
int32_t vm_in_zone_rectangle(const vm_zone* zone, vm_real dp_Pa, vm_real q_m3_per_s);

/* 1 when the point lies inside the polygons (even-odd rule; a point exactly on an edge may
 * count either way), else 0. Without rings (ring_total == 0) this is vm_in_zone_rectangle.
 * Malformed ring tables (indices outside the arrays) give 0. */
int32_t vm_in_zone(const vm_zone* zone, vm_real dp_Pa, vm_real q_m3_per_s);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_ZONE_H */

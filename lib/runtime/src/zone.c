/* Zone of confidence check: rectangle and even-odd point-in-polygon. */
#include "runtime/zone.h"

int32_t vm_in_zone_rectangle(const vm_zone* zone, vm_real dp_Pa, vm_real q_m3_per_s) {
  if (zone == 0 || zone->empty) return 0;
  /* Comparisons with NaN are false, so NaN inputs are outside. */
  return (dp_Pa >= zone->rect_dp_min_Pa && dp_Pa <= zone->rect_dp_max_Pa && q_m3_per_s >= zone->rect_q_min_m3_per_s &&
          q_m3_per_s <= zone->rect_q_max_m3_per_s)
             ? 1
             : 0;
}

int32_t vm_in_zone(const vm_zone* zone, vm_real dp_Pa, vm_real q_m3_per_s) {
  int32_t ring, i, j, inside = 0;
  if (zone == 0 || zone->empty) return 0;
  if (zone->ring_total == 0) return vm_in_zone_rectangle(zone, dp_Pa, q_m3_per_s);
  if (zone->ring_total < 0 || zone->ring_total > VM_ZONE_MAX_RINGS) return 0;
  if (!vm_is_finite(dp_Pa) || !vm_is_finite(q_m3_per_s)) return 0;
  for (ring = 0; ring < zone->ring_total; ++ring) {
    const int32_t start = zone->ring_start[ring];
    const int32_t count = zone->ring_count[ring];
    if (start < 0 || count < 0 || count > VM_ZONE_MAX_VERTICES || start > VM_ZONE_MAX_VERTICES - count) {
      return 0;
    }
    /* Crossing number: count edges crossed by the ray dp -> +infinity at height q. */
    for (i = 0, j = count - 1; i < count; j = i++) {
      const vm_real qi = zone->q_m3_per_s[start + i], qj = zone->q_m3_per_s[start + j];
      const vm_real pi = zone->dp_Pa[start + i], pj = zone->dp_Pa[start + j];
      if ((qi > q_m3_per_s) != (qj > q_m3_per_s) && dp_Pa < pj + (pi - pj) * (q_m3_per_s - qj) / (qi - qj)) {
        inside = !inside;
      }
    }
  }
  return inside;
}

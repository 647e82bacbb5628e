/* Modified orifice equation (eq 3.8) and its safeguarded Newton inverse (eq 5.4). */
#include "runtime/valve_map.h"

/* K(x, dP) = (C1 + C2 e^{C3 x}) dP + C4 + C5 e^{C6 x} (eqs 3.4-3.7) and dK/dx. */
static void vm_discharge_factor(const vm_valve_map* map, vm_real x_m, vm_real dp_Pa, vm_real* k, vm_real* dk_dx) {
  const vm_real e_slope = VM_EXP(map->c[2] * x_m);
  const vm_real e_intercept = VM_EXP(map->c[5] * x_m);
  *k = (map->c[0] + map->c[1] * e_slope) * dp_Pa + map->c[3] + map->c[4] * e_intercept;
  *dk_dx = map->c[1] * map->c[2] * e_slope * dp_Pa + map->c[4] * map->c[5] * e_intercept;
}

static int vm_in_domain(const vm_map_domain* d, vm_real x_m, vm_real dp_Pa, vm_real q) {
  return x_m >= d->x_min_m && x_m <= d->x_max_m && dp_Pa >= d->dp_min_Pa && dp_Pa <= d->dp_max_Pa &&
         q >= d->q_min_m3_per_s && q <= d->q_max_m3_per_s;
}

vm_status vm_valve_map_check(const vm_valve_map* map) {
  int i;
  if (map == 0) return VM_STATUS_INVALID_ARGUMENT;
  for (i = 0; i < 6; ++i) {
    if (!vm_is_finite(map->c[i])) return VM_STATUS_INVALID_ARGUMENT;
  }
  if (!vm_is_finite(map->spool_min_m) || !vm_is_finite(map->spool_max_m) || !vm_is_finite(map->domain.x_min_m) ||
      !vm_is_finite(map->domain.x_max_m) || !vm_is_finite(map->domain.dp_min_Pa) ||
      !vm_is_finite(map->domain.dp_max_Pa) || !vm_is_finite(map->domain.q_min_m3_per_s) ||
      !vm_is_finite(map->domain.q_max_m3_per_s)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  if (!(map->spool_min_m >= 0) || !(map->spool_max_m > map->spool_min_m) || !(map->domain.dp_max_Pa > 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  return VM_OK;
}

vm_status vm_flow_from_spool(const vm_valve_map* map, vm_real x_m, vm_real dp_Pa, vm_real* q_m3_per_s) {
  vm_status status = VM_OK;
  vm_real k, dk_dx, q;
  if (q_m3_per_s == 0) return VM_STATUS_INVALID_ARGUMENT;
  *q_m3_per_s = 0;
  if (vm_valve_map_check(map) != VM_OK) return VM_STATUS_INVALID_ARGUMENT;
  if (!vm_is_finite(x_m) || !vm_is_finite(dp_Pa)) return VM_STATUS_NONFINITE_INPUT;
  if (!(dp_Pa > 0)) return VM_STATUS_DP_NONPOSITIVE;
  if (x_m < 0 || x_m > map->spool_max_m) {
    x_m = vm_clamp(x_m, 0, map->spool_max_m);
    status |= VM_STATUS_CLAMPED;
  }
  if (dp_Pa > map->domain.dp_max_Pa) {
    dp_Pa = map->domain.dp_max_Pa;
    status |= VM_STATUS_CLAMPED;
  }
  vm_discharge_factor(map, x_m, dp_Pa, &k, &dk_dx);
  q = k * x_m * VM_SQRT(dp_Pa); /* eq 3.8 */
  if (!vm_is_finite(q) || q < 0) return status | VM_STATUS_INVALID_ARGUMENT;
  if (!vm_in_domain(&map->domain, x_m, dp_Pa, q)) status |= VM_STATUS_OUT_OF_ZONE;
  *q_m3_per_s = q;
  return status;
}

vm_status vm_spool_from_flow(const vm_valve_map* map, vm_real q_m3_per_s, vm_real dp_Pa, vm_real* x_m,
                             int32_t* iterations) {
  vm_status status = VM_OK;
  vm_real target, lo, hi, x, k, dk_dx, h, dh_dx, step, x_next;
  int32_t n = 0;
  int converged = 0;
  if (iterations != 0) *iterations = 0;
  if (x_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *x_m = 0;
  if (vm_valve_map_check(map) != VM_OK) return VM_STATUS_INVALID_ARGUMENT;
  lo = map->spool_min_m;
  hi = map->spool_max_m;
  *x_m = lo;
  if (!vm_is_finite(q_m3_per_s) || !vm_is_finite(dp_Pa)) return VM_STATUS_NONFINITE_INPUT;
  if (!(dp_Pa > 0)) return VM_STATUS_DP_NONPOSITIVE;
  if (q_m3_per_s < 0) return VM_STATUS_CLAMPED;
  if (dp_Pa > map->domain.dp_max_Pa) {
    dp_Pa = map->domain.dp_max_Pa;
    status |= VM_STATUS_CLAMPED;
  }
  /* Solve h(x) = K(x, dP) x - q / sqrt(dP) = 0 (eq 5.4); h is increasing on [lo, hi]. */
  target = q_m3_per_s / VM_SQRT(dp_Pa);
  vm_discharge_factor(map, lo, dp_Pa, &k, &dk_dx);
  if (k * lo - target >= 0) {
    if (lo > 0 && q_m3_per_s > 0) status |= VM_STATUS_CLAMPED;
    x = lo;
    converged = 1;
  } else {
    vm_discharge_factor(map, hi, dp_Pa, &k, &dk_dx);
    if (!(k * hi - target > 0)) {
      if (k * hi - target < 0) status |= VM_STATUS_CLAMPED;
      x = hi;
      converged = 1;
    } else {
      /* Start from the orifice law with K frozen at the upper end: exact for constant K. */
      x = vm_clamp(target / k, lo, hi);
    }
  }
  while (!converged && n < VM_INVERSE_MAX_ITERATIONS) {
    ++n;
    vm_discharge_factor(map, x, dp_Pa, &k, &dk_dx);
    h = k * x - target;
    if (h == 0) break;
    if (h < 0) {
      lo = x;
    } else {
      hi = x;
    }
    dh_dx = k + x * dk_dx;
    step = (dh_dx > 0) ? h / dh_dx : 0;
    x_next = x - step;
    if (!(dh_dx > 0) || !(x_next > lo && x_next < hi)) {
      x_next = lo + (hi - lo) / 2; /* safeguard: bisection keeps the bracket */
      step = x - x_next;
    }
    x = x_next;
    if ((step < 0 ? -step : step) <= 4 * VM_REAL_EPSILON * x || hi - lo <= 4 * VM_REAL_EPSILON * hi) {
      converged = 1;
    }
  }
  if (!converged && n >= VM_INVERSE_MAX_ITERATIONS) status |= VM_STATUS_NOT_CONVERGED;
  if (iterations != 0) *iterations = n;
  if (!vm_in_domain(&map->domain, x, dp_Pa, q_m3_per_s)) status |= VM_STATUS_OUT_OF_ZONE;
  *x_m = x;
  return status;
}

/* Recursive least squares on C1, C2, C4, C5 of eq 3.8 (runtime/map_update.h). */
#include "runtime/map_update.h"

/* Indices of the adapted coefficients in vm_valve_map.c. */
static const int vm_adapted[VM_MAP_UPDATE_PARAMETERS] = {0, 1, 3, 4};

/* Q(x_k, dP) / sqrt(dP) = x_k K(x_k, dP) at grid point k for coefficients c. */
static vm_real vm_grid_flow(const vm_map_update_state* s, const vm_real* c, int k, vm_real dp_Pa) {
  const vm_real x = s->grid_x_m[k];
  return x * ((c[0] + c[1] * s->grid_e3[k]) * dp_Pa + c[3] + c[4] * s->grid_e6[k]);
}

/* 1 when the map of coefficients c rises from each grid opening to the next at both ends of
 * the domain's pressure drop (K is linear in dP, so rising at both ends is rising between). */
static int vm_increasing(const vm_map_update_state* s, const vm_real* c) {
  int k;
  const vm_real dp_ends[2] = {s->exported.domain.dp_min_Pa, s->exported.domain.dp_max_Pa};
  int end;
  for (end = 0; end < 2; ++end) {
    vm_real previous = vm_grid_flow(s, c, 0, dp_ends[end]);
    for (k = 1; k < VM_MAP_UPDATE_GRID; ++k) {
      const vm_real next = vm_grid_flow(s, c, k, dp_ends[end]);
      if (!(next > previous)) return 0;
      previous = next;
    }
  }
  return 1;
}

static void vm_reset_covariance(vm_map_update_state* s) {
  int i, j;
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
    for (j = 0; j < VM_MAP_UPDATE_PARAMETERS; ++j) s->p[i][j] = i == j ? s->config.covariance_initial : 0;
  }
}

vm_status vm_map_update_init(vm_map_update_state* state, const vm_valve_map* map, const vm_map_update_config* config) {
  int i, k;
  if (state == 0 || map == 0 || config == 0) return VM_STATUS_INVALID_ARGUMENT;
  if (vm_valve_map_check(map) != VM_OK) return VM_STATUS_INVALID_ARGUMENT;
  if (!(map->domain.dp_min_Pa > 0) || !(map->domain.dp_max_Pa > map->domain.dp_min_Pa) ||
      !(map->domain.q_max_m3_per_s > 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
    if (!(map->c[vm_adapted[i]] != 0)) return VM_STATUS_INVALID_ARGUMENT;
  }
  if (!vm_is_finite(config->forgetting) || !(config->forgetting > 0) || !(config->forgetting <= 1) ||
      !vm_is_finite(config->bound) || !(config->bound > 0) || !(config->bound < 1) ||
      !vm_is_finite(config->covariance_initial) || !(config->covariance_initial > 0) ||
      !vm_is_finite(config->covariance_max) || !(config->covariance_max >= 4 * config->covariance_initial) ||
      !vm_is_finite(config->common_drift) || !(config->common_drift >= 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  state->exported = *map;
  state->map = *map;
  state->config = *config;
  state->q_scale_m3_per_s = map->domain.q_max_m3_per_s;
  state->updates = 0;
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) state->theta[i] = 1;
  vm_reset_covariance(state);
  for (k = 0; k < VM_MAP_UPDATE_GRID; ++k) {
    const vm_real x =
        map->spool_min_m + (map->spool_max_m - map->spool_min_m) * (vm_real)k / (vm_real)(VM_MAP_UPDATE_GRID - 1);
    state->grid_x_m[k] = x;
    state->grid_e3[k] = VM_EXP(map->c[2] * x);
    state->grid_e6[k] = VM_EXP(map->c[5] * x);
  }
  /* The exported map is the fallback: it must pass the check every candidate must pass. */
  if (!vm_increasing(state, map->c)) return VM_STATUS_INVALID_ARGUMENT;
  return VM_OK;
}

vm_status vm_map_update_step(vm_map_update_state* state, const vm_zone* zone, vm_real x_m, vm_real dp_Pa,
                             vm_real q_m3_per_s, int32_t steady) {
  const vm_map_domain* d;
  const vm_real* c0;
  vm_real phi[VM_MAP_UPDATE_PARAMETERS], p_phi[VM_MAP_UPDATE_PARAMETERS];
  vm_real theta[VM_MAP_UPDATE_PARAMETERS], p[VM_MAP_UPDATE_PARAMETERS][VM_MAP_UPDATE_PARAMETERS];
  vm_real candidate[6];
  vm_real root_dp, e3, e6, denominator, error, trace, lambda;
  vm_status status = VM_OK;
  int i, j;
  if (state == 0) return VM_STATUS_INVALID_ARGUMENT;
  if (!vm_is_finite(x_m) || !vm_is_finite(dp_Pa) || !vm_is_finite(q_m3_per_s)) {
    return VM_STATUS_NOT_UPDATED | VM_STATUS_NONFINITE_INPUT;
  }
  d = &state->exported.domain;
  if (!(x_m >= d->x_min_m && x_m <= d->x_max_m && dp_Pa >= d->dp_min_Pa && dp_Pa <= d->dp_max_Pa &&
        q_m3_per_s >= d->q_min_m3_per_s && q_m3_per_s <= d->q_max_m3_per_s) ||
      (zone != 0 && !vm_in_zone(zone, dp_Pa, q_m3_per_s))) {
    return VM_STATUS_NOT_UPDATED | VM_STATUS_OUT_OF_ZONE;
  }
  if (!steady) return VM_STATUS_NOT_UPDATED;

  /* Regressors: each term's flow at the exported map, over q_scale (header comment). */
  c0 = state->exported.c;
  root_dp = VM_SQRT(dp_Pa);
  e3 = VM_EXP(c0[2] * x_m);
  e6 = VM_EXP(c0[5] * x_m);
  phi[0] = c0[0] * x_m * dp_Pa * root_dp / state->q_scale_m3_per_s;
  phi[1] = c0[1] * x_m * e3 * dp_Pa * root_dp / state->q_scale_m3_per_s;
  phi[2] = c0[3] * x_m * root_dp / state->q_scale_m3_per_s;
  phi[3] = c0[4] * x_m * e6 * root_dp / state->q_scale_m3_per_s;

  /* RLS with forgetting: k = P phi / (lambda + phi' P phi), theta += k e,
   * P = (P - k phi' P) / lambda. */
  lambda = state->config.forgetting;
  denominator = lambda;
  error = q_m3_per_s / state->q_scale_m3_per_s;
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
    p_phi[i] = 0;
    for (j = 0; j < VM_MAP_UPDATE_PARAMETERS; ++j) p_phi[i] += state->p[i][j] * phi[j];
    denominator += phi[i] * p_phi[i];
    error -= phi[i] * state->theta[i];
  }
  if (!vm_is_finite(denominator) || !(denominator > 0) || !vm_is_finite(error)) {
    return VM_STATUS_NOT_UPDATED | VM_STATUS_NONFINITE_INPUT;
  }
  trace = 0;
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
    const vm_real lo = 1 - state->config.bound, hi = 1 + state->config.bound;
    theta[i] = state->theta[i] + p_phi[i] / denominator * error;
    if (!(theta[i] >= lo && theta[i] <= hi)) {
      theta[i] = vm_clamp(theta[i], lo, hi);
      status |= VM_STATUS_CLAMPED;
    }
    for (j = 0; j <= i; ++j) {
      /* Symmetric by construction: (P phi)(P phi)' is, so the lower half is mirrored. */
      p[i][j] = (state->p[i][j] - p_phi[i] * p_phi[j] / denominator) / lambda + state->config.common_drift;
      p[j][i] = p[i][j];
    }
    trace += p[i][i];
  }
  if (!vm_is_finite(trace) || !(trace > 0)) {
    vm_reset_covariance(state); /* lost positive definiteness to round-off: start afresh */
    return VM_STATUS_NOT_UPDATED;
  }
  if (trace > state->config.covariance_max) {
    const vm_real shrink = state->config.covariance_max / trace;
    for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
      for (j = 0; j < VM_MAP_UPDATE_PARAMETERS; ++j) p[i][j] *= shrink;
    }
  }

  for (i = 0; i < 6; ++i) candidate[i] = c0[i];
  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) candidate[vm_adapted[i]] = c0[vm_adapted[i]] * theta[i];
  if (!vm_increasing(state, candidate)) return status | VM_STATUS_MAP_HELD;

  for (i = 0; i < VM_MAP_UPDATE_PARAMETERS; ++i) {
    state->theta[i] = theta[i];
    for (j = 0; j < VM_MAP_UPDATE_PARAMETERS; ++j) state->p[i][j] = p[i][j];
  }
  for (i = 0; i < 6; ++i) state->map.c[i] = candidate[i];
  ++state->updates;
  return status;
}

const vm_valve_map* vm_map_update_map(const vm_map_update_state* state) { return state == 0 ? 0 : &state->map; }

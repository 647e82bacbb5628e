/* No heap in the runtime: the allocator is wrapped at link time (-Wl,--wrap=malloc,...), so any
 * allocation made from the runtime's objects goes through the counters below. Every public
 * function runs over ordinary and hostile inputs; the test fails if a counter moved.
 * The map coefficients are an arbitrary valid map (not the thesis's): any would do. */
#include <stddef.h>

#include "runtime/runtime.h"

void* __real_malloc(size_t size);
void* __real_calloc(size_t count, size_t size);
void* __real_realloc(void* p, size_t size);
void __real_free(void* p);

static long allocations = 0;
void* __wrap_malloc(size_t size) {
  ++allocations;
  return __real_malloc(size);
}
void* __wrap_calloc(size_t count, size_t size) {
  ++allocations;
  return __real_calloc(count, size);
}
void* __wrap_realloc(void* p, size_t size) {
  ++allocations;
  return __real_realloc(p, size);
}
void __wrap_free(void* p) {
  ++allocations;
  __real_free(p);
}

int main(void) {
  static const vm_real inputs[] = {0, 1e-4, 2e-3, 3e6, -1, 1e300, -1e300, 1e-300};
  vm_feedforward_controller c = {0};
  vm_feedforward_state state = {0};
  vm_first_order_inverse_params solver = {1e6, 1e-3};
  vm_first_order_inverse_state solver_state = {0};
  size_t i, j;
  const size_t n = sizeof inputs / sizeof inputs[0];
  vm_valve_map map = {{1e-11, 5e-11, -1e4, 5e-4, 2e-3, -1e4}, 0, 4e-3, {1e-4, 4e-3, 1e5, 1e7, 0, 1e-3}};
  c.metering.meter_in = map;
  c.metering.meter_out = map;
  c.arm.l_bc_m = 0.6;
  c.arm.l_ac_m = 0.35;
  c.arm.theta_min_rad = -0.3;
  c.arm.theta_max_rad = 0.5;
  c.arm.piston_area_m2 = 2e-3;
  c.zone.ring_total = 1;
  c.zone.ring_count[0] = 3;
  c.zone.dp_Pa[1] = 1e7;
  c.zone.q_m3_per_s[2] = 1e-3;
  c.spool.a[0][0] = 0.9;
  c.spool.b[0] = 0.1;
  c.spool.c[0] = 1;
  c.spool.proportional_V_per_m = 1e4;
  c.spool.integral_V_per_m_s = 1e5;
  c.spool.period_s = 1e-3;
  c.spool.voltage_min_V = -3;
  c.spool.voltage_max_V = 3;
  c.spool.command_limit_m = 4e-3;
  c.reversal_lead_s = 0.2;
  allocations = 0;
  {
    static vm_map_update_state adapting;
    const vm_map_update_config adapt = {0.999, 0.2, 10, 1000, 1e-6};
    vm_map_update_init(&adapting, &map, &adapt);
    for (i = 0; i < n; ++i) {
      for (j = 0; j < n; ++j) vm_map_update_step(&adapting, &c.zone, inputs[i], inputs[j], inputs[j] * 1e-10, 1);
    }
    vm_map_update_map(&adapting);
  }
  {
    const vm_steady_flow_gate gate = {0.1, 0.05};
    vm_steady_flow_state steady = {0, 0, 0};
    for (i = 0; i < n; ++i) {
      for (j = 0; j < n; ++j) vm_steady_flow_step(&gate, &steady, inputs[i], inputs[j], 1e-3);
    }
  }
  for (i = 0; i < n; ++i) {
    for (j = 0; j < n; ++j) {
      vm_real out = 0, out2 = 0;
      int32_t iterations = 0;
      vm_feedforward_input in;
      vm_feedforward_output result;
      vm_flow_from_spool(&map, inputs[i], inputs[j], &out);
      vm_spool_from_flow(&map, inputs[i], inputs[j], &out, &iterations);
      vm_first_order_inverse_step(&map, &solver, &solver_state, inputs[i], inputs[j], &out);
      vm_spool_from_blank_flow(&c.metering, inputs[i], inputs[j], inputs[i], 0, &out, &out2);
      vm_spool_opening_start(&c.metering, (int32_t)(i & 1), inputs[i], inputs[j], 0, &out);
      vm_in_zone(&c.zone, inputs[i], inputs[j]);
      vm_in_zone_rectangle(&c.zone, inputs[i], inputs[j]);
      vm_spool_controller_step(&c.spool, &state.spool, inputs[i], inputs[j], &out, &out2);
      vm_actuator_length_from_angle(&c.arm, inputs[i], &out);
      vm_actuator_velocity_from_angular_velocity(&c.arm, inputs[i], inputs[j], &out);
      in.theta_dot_desired_rad_per_s = inputs[i];
      in.theta_rad = inputs[j];
      in.supply_Pa = 7e6;
      in.blank_Pa = inputs[j];
      in.tank_Pa = 0;
      in.spool_measured_m = inputs[i];
      in.theta_dot_desired_reversal_rad_per_s = -inputs[i];
      vm_feedforward_step(&c, &state, &in, &result);
    }
  }
  /* The exit code is the test: 0 allocations expected. */
  return allocations == 0 ? 0 : 1;
}

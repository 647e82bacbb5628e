/* A firmware as a developer would write it around the generated header (scripts/test --cross):
 * the feedforward controller of thesis Ch. 5 built from the header's structs, one control period
 * through it, and one online map update (runtime/map_update.h) on the meter-in map. Linked for a
 * Cortex-M4F with no start files: `main` is the entry point, and the result goes to a volatile
 * sink so the linker keeps every call. The arm's geometry is a placeholder (the header holds the
 * valve, not the machine); the update's settings are the header's when it has them. */
#include "valve_params.h"

volatile vm_real vm_firmware_sink;
volatile vm_status vm_firmware_status;

int main(void) {
  static vm_feedforward_controller controller;
  static vm_feedforward_state state;
  static vm_map_update_state adaptation;
#if VALVE_HAS_MAP_UPDATE
  const vm_map_update_config adapt_config = valve_map_update_config;
  const vm_steady_flow_gate gate = valve_steady_flow_gate;
#else
  const vm_map_update_config adapt_config = {1.0f, 0.2f, 1e-4f, 1.0f, 1e-4f};
  const vm_steady_flow_gate gate = {0.05f, 0.05f};
#endif
  static vm_steady_flow_state steady;
  vm_feedforward_input input = {0.1f, 0.2f, 20e6f, 5e6f, 0.1e6f, 1e-3f, 0.1f};
  vm_feedforward_output output;
  vm_status status;
  controller.arm.l_bc_m = 0.6f;
  controller.arm.l_ac_m = 0.35f;
  controller.arm.theta_min_rad = -0.3f;
  controller.arm.theta_max_rad = 0.5f;
  controller.arm.piston_area_m2 = 2e-3f;
  controller.metering = valve_metering;
#if VALVE_HAS_ZONE
  controller.zone = valve_zone;
  controller.zone_meter_out = valve_zone;
#endif
#if VALVE_HAS_SPOOL_CONTROLLER
  controller.spool = valve_spool_controller;
  controller.preview_s = valve_preview_s;
  controller.reversal_lead_s = valve_reversal_lead_s;
#endif
  status = vm_feedforward_step(&controller, &state, &input, &output);
  status |= vm_map_update_init(&adaptation, &valve_map, &adapt_config);
  status |= vm_map_update_step(
      &adaptation, 0, output.spool_command_m, output.dp_Pa, output.flow_desired_m3_per_s,
      vm_steady_flow_step(&gate, &steady, output.spool_command_m, output.flow_desired_m3_per_s, 1e-3f));
  vm_firmware_sink = output.voltage_V + vm_map_update_map(&adaptation)->c[0];
  vm_firmware_status = status;
  return 0;
}

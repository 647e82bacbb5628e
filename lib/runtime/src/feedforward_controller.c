/* Linearizing feedforward velocity controller, thesis Fig. 5.8. */
#include "runtime/feedforward_controller.h"

vm_status vm_feedforward_step(const vm_feedforward_controller* params, vm_feedforward_state* state,
                              const vm_feedforward_input* input, vm_feedforward_output* output) {
  vm_status status;
  vm_real velocity = 0, velocity_ahead = 0, flow, spool = 0, dp = 0, voltage = 0, theta;
  if (output == 0) return VM_STATUS_INVALID_ARGUMENT;
  output->voltage_V = 0;
  output->spool_command_m = 0;
  output->flow_desired_m3_per_s = 0;
  output->actuator_velocity_m_per_s = 0;
  output->dp_Pa = 0;
  output->in_zone = 0;
  output->reversing = 0;
  if (params == 0 || state == 0 || input == 0) return VM_STATUS_INVALID_ARGUMENT;
  if (!vm_is_finite(params->preview_s) || !(params->preview_s >= 0) || !vm_is_finite(params->reversal_lead_s) ||
      !(params->reversal_lead_s >= 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  /* Kinematics where the arm will be when the spool delivers this flow, kept inside the range of
   * motion (a prediction past a stop is no measurement out of range: no CLAMPED flag for it);
   * without preview, or for a measured angle outside the range, exactly the measured angle. */
  theta = input->theta_rad;
  if (params->preview_s > 0 && theta >= params->arm.theta_min_rad && theta <= params->arm.theta_max_rad) {
    theta = vm_clamp(theta + params->preview_s * input->theta_dot_desired_rad_per_s, params->arm.theta_min_rad,
                     params->arm.theta_max_rad);
  }
  status =
      vm_actuator_velocity_from_angular_velocity(&params->arm, theta, input->theta_dot_desired_rad_per_s, &velocity);
  flow = params->arm.piston_area_m2 * velocity; /* leakage neglected (Sec. 5.2) */
  status |=
      vm_spool_from_blank_flow(&params->metering, flow, input->supply_Pa, input->blank_Pa, input->tank_Pa, &spool, &dp);
  /* Reversal ahead (deadzone compensation): the flow wanted reversal_lead_s from now goes the other
   * way, so the spool is sent to where the other edge starts to pass flow; it slews across the
   * overlap and passes null about when the flow reverses. */
  if (params->reversal_lead_s > 0 && flow != 0) {
    status |= vm_actuator_velocity_from_angular_velocity(&params->arm, theta,
                                                         input->theta_dot_desired_reversal_rad_per_s, &velocity_ahead);
    if (velocity_ahead * velocity < 0) {
      status |= vm_spool_opening_start(&params->metering, velocity_ahead > 0, input->supply_Pa, input->blank_Pa,
                                       input->tank_Pa, &spool);
      output->reversing = 1;
    }
  }
  /* A stop (no flow) is safe anywhere; a flow is trusted only inside its edge's zone. */
  output->in_zone = flow == 0  ? 1
                    : flow > 0 ? vm_in_zone(&params->zone, dp, flow)
                               : vm_in_zone(&params->zone_meter_out, dp, -flow);
  if (!output->in_zone) status |= VM_STATUS_OUT_OF_ZONE;
  status |= vm_spool_controller_step(&params->spool, &state->spool, spool, input->spool_measured_m, &voltage, 0);
  output->voltage_V = voltage;
  output->spool_command_m = spool;
  output->flow_desired_m3_per_s = flow;
  output->actuator_velocity_m_per_s = velocity;
  output->dp_Pa = dp;
  return status;
}

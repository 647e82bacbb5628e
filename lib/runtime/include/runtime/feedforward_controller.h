/* The linearizing feedforward velocity controller (thesis Ch. 5, Fig. 5.8), one call per control
 * period: desired arm angular velocity -> actuator velocity (eq 4.21) -> desired blank-side flow
 * (piston area, leakage neglected, Sec. 5.2) -> signed spool position (inverse map with
 * bidirectional metering, Sec. 5.3, Fig. 5.7) -> model-reference spool controller (Sec. 2.3)
 * -> valve voltage.
 *
 * Preview (thesis future work 1, one step further): the spool reaches its command only after the
 * reference model's lag, so the flow commanded now arrives about preview_s later. The desired
 * trajectory of a planned motion is known ahead, so the caller passes the desired angular
 * velocity at t + preview_s instead of at t, and the controller evaluates the kinematics (eq 4.21)
 * at the angle the arm is expected to have by then, theta + preview_s theta_d'(t + preview_s).
 * The controller cannot see the future itself: reading the trajectory ahead is the caller's part.
 * preview_s = 0 is the thesis's controller exactly (the desired velocity now, the angle now).
 *
 * Reversal lead (deadzone compensation, thesis future work 4): each edge's map passes flow only
 * from its opening start (the fitted map's zero of K, eq 3.8: the overlap plus the notches the
 * map does not describe), so a reversal moves the spool from one edge's opening start to the
 * other's, across the overlap, at its slew limit. The caller also passes the desired angular
 * velocity at t + reversal_lead_s; when the flow it asks for has the other sign than the flow
 * commanded now, the spool is sent straight to the other edge's opening start, so that it passes
 * null at the reversal instead of starting to cross there. reversal_lead_s = 0: no lead. */
#ifndef VM_RUNTIME_FEEDFORWARD_CONTROLLER_H
#define VM_RUNTIME_FEEDFORWARD_CONTROLLER_H

#include "runtime/arm_kinematics.h"
#include "runtime/metering.h"
#include "runtime/spool_controller.h"
#include "runtime/types.h"
#include "runtime/zone.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vm_feedforward_controller {
  vm_arm arm;
  vm_metering metering;
  vm_zone zone; /* zone of the meter-in map: checked on the meter-in side's (dP, Q) */
  vm_spool_controller spool;
  /* Preview time T_p (s), >= 0: the lag of the spool reference model, written by `valvemap export`
   * as <prefix>_preview_s. Its mean delay (centroid of the impulse response h[j] = C A^(j-1) B,
   * the reference model as vm_spool_controller_step runs it, period T):
   *   T_p = T sum_j j h[j] / sum_j h[j] = T C (I - A)^-2 B / (C (I - A)^-1 B)
   * A slow command r(t) comes out of the model as about r(t - T_p) (the phase of the model at
   * low frequency is -w T_p), so commanding r(t + T_p) puts x_ref on r(t).
   * 0: no preview. */
  vm_real preview_s;
  /* Zone of the meter-out map, checked on the meter-out side's (dP, |Q|) when the actuator
   * retracts: each edge's map is trusted where that map was validated (<prefix>_zone_meter_out;
   * a copy of `zone` where the meter-out edge reuses the meter-in map, thesis Sec. 5.3). */
  vm_zone zone_meter_out;
  /* Reversal lead (s), >= 0: half the time the spool needs to cross the overlap from one edge's
   * opening start to the other's at its slew rate (<prefix>_reversal_lead_s, `valvemap export`),
   * so the crossing is centred on the reversal. 0: the spool starts across at the reversal. */
  vm_real reversal_lead_s;
} vm_feedforward_controller;

typedef struct vm_feedforward_state {
  vm_spool_controller_state spool;
} vm_feedforward_state;

/* Measurements and the operator's demand for one period (SI). */
typedef struct vm_feedforward_input {
  vm_real theta_dot_desired_rad_per_s; /* desired at t + params->preview_s (rad/s) */
  vm_real theta_rad;                   /* measured arm angle (RVDT), rad */
  vm_real supply_Pa;
  vm_real blank_Pa; /* blank (piston) side of the actuator */
  vm_real tank_Pa;
  vm_real spool_measured_m;                     /* LVDT on the spool */
  vm_real theta_dot_desired_reversal_rad_per_s; /* desired at t + params->reversal_lead_s (rad/s);
                                                   only its sign is used */
} vm_feedforward_input;

typedef struct vm_feedforward_output {
  vm_real voltage_V;             /* valve command */
  vm_real spool_command_m;       /* signed desired spool position */
  vm_real flow_desired_m3_per_s; /* blank-side flow, + extends */
  vm_real actuator_velocity_m_per_s;
  vm_real dp_Pa;     /* pressure drop across the active edge */
  int32_t in_zone;   /* 1 when (dp, |flow|) is inside the active edge's zone, or no
                        flow wanted */
  int32_t reversing; /* 1 when the spool is sent to the other edge's opening start
                        ahead of a reversal (spool_command_m is that opening) */
} vm_feedforward_output;

/* One control period. The status ORs those of the stages; VM_STATUS_OUT_OF_ZONE also when the
 * operating point is outside the zone (of the flow wanted now, also while reversing). A preview_s
 * or reversal_lead_s that is negative or not finite: VM_STATUS_INVALID_ARGUMENT and zero outputs.
 * Outputs are always finite. */
vm_status vm_feedforward_step(const vm_feedforward_controller* params, vm_feedforward_state* state,
                              const vm_feedforward_input* input, vm_feedforward_output* output);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_FEEDFORWARD_CONTROLLER_H */

/* The linearizing feedforward velocity controller (thesis Ch. 5, Fig. 5.8), one call per control
 * period: desired arm angular velocity -> actuator velocity (eq 4.21) -> desired blank-side flow
 * (piston area, leakage neglected, Sec. 5.2) -> signed spool position (inverse map with
 * bidirectional metering, Sec. 5.3, Fig. 5.7) -> model-reference spool controller (Sec. 2.3)
 * -> valve voltage. */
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
  vm_zone zone;  /* checked on the meter-in side's (dP, Q), and on the meter-out side's */
  vm_spool_controller spool;
} vm_feedforward_controller;

typedef struct vm_feedforward_state {
  vm_spool_controller_state spool;
} vm_feedforward_state;

/* Measurements and the operator's demand for one period (SI). */
typedef struct vm_feedforward_input {
  vm_real theta_dot_desired_rad_per_s;
  vm_real theta_rad;        /* measured arm angle (RVDT), rad */
  vm_real supply_Pa;
  vm_real blank_Pa;         /* blank (piston) side of the actuator */
  vm_real tank_Pa;
  vm_real spool_measured_m; /* LVDT on the spool */
} vm_feedforward_input;

typedef struct vm_feedforward_output {
  vm_real voltage_V;               /* valve command */
  vm_real spool_command_m;         /* signed desired spool position */
  vm_real flow_desired_m3_per_s;   /* blank-side flow, + extends */
  vm_real actuator_velocity_m_per_s;
  vm_real dp_Pa;                   /* pressure drop across the active edge */
  int32_t in_zone;                 /* 1 when (dp, |flow|) is inside the zone, or no flow wanted */
} vm_feedforward_output;

/* One control period. The status ORs those of the stages; VM_STATUS_OUT_OF_ZONE also when the
 * operating point is outside the zone. Outputs are always finite. */
vm_status vm_feedforward_step(const vm_feedforward_controller* params,
                              vm_feedforward_state* state, const vm_feedforward_input* input,
                              vm_feedforward_output* output);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_FEEDFORWARD_CONTROLLER_H */

/* Kinematics of the single-link arm (thesis Ch. 4, Figs. 4.1-4.4): the actuator AB joins the
 * fixed pivot A to the arm at B; the arm turns about the fixed pivot C, with A at distance l_AC
 * from C along the vertical. theta is the arm angle from horizontal (up positive, eq 4.2
 * offset: theta* = theta - atan(|r_BD| / |r_DC|)).
 *
 *   l_AB = l_BC cos(theta*) / cos(atan((l_BC sin theta* + l_AC) / (l_BC cos theta*)))   (eq 4.11)
 *        = sqrt((l_BC cos theta*)^2 + (l_BC sin theta* + l_AC)^2)
 *   l_AB' = theta' l_BC sin(alpha - theta*) = theta' l_BC l_AC cos(theta*) / l_AB   (eqs 4.17, 4.21)
 *
 * The second forms are the same equations without the inverse trigonometric functions (eq 4.21
 * as printed misplaces a parenthesis of eq 4.20's law of sines). Uses sin and cos of theta*. */
#ifndef VM_RUNTIME_ARM_KINEMATICS_H
#define VM_RUNTIME_ARM_KINEMATICS_H

#include "runtime/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vm_arm {
  vm_real l_bc_m;           /* pivot C to actuator joint B (m), > 0 */
  vm_real l_ac_m;           /* pivot C to actuator base A (m), > 0 */
  vm_real theta_offset_rad; /* atan(|r_BD| / |r_DC|) of eq 4.2 (rad) */
  vm_real theta_min_rad;    /* range of motion (rad); angles are clamped to it */
  vm_real theta_max_rad;
  vm_real piston_area_m2; /* blank-side piston area (m^2), > 0: flow = area x l_AB' */
} vm_arm;

/* Actuator length l_AB (m) at arm angle theta_rad, eq 4.11. theta outside the range is clamped
 * (VM_STATUS_CLAMPED); NaN gives the length at theta_min (VM_STATUS_NONFINITE_INPUT). */
vm_status vm_actuator_length_from_angle(const vm_arm* arm, vm_real theta_rad, vm_real* length_m);

/* Actuator velocity l_AB' (m/s) at arm angle theta_rad (rad) and angular velocity
 * theta_dot_rad_per_s (rad/s), eq 4.21. NaN inputs give 0 (VM_STATUS_NONFINITE_INPUT). */
vm_status vm_actuator_velocity_from_angular_velocity(const vm_arm* arm, vm_real theta_rad, vm_real theta_dot_rad_per_s,
                                                     vm_real* velocity_m_per_s);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_ARM_KINEMATICS_H */

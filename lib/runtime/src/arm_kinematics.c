/* Single-link arm kinematics, thesis eqs 4.2, 4.11, 4.17-4.21. */
#include "runtime/arm_kinematics.h"

static int vm_arm_usable(const vm_arm* arm) {
  return arm != 0 && vm_is_finite(arm->l_bc_m) && vm_is_finite(arm->l_ac_m) && vm_is_finite(arm->theta_offset_rad) &&
         vm_is_finite(arm->theta_min_rad) && vm_is_finite(arm->theta_max_rad) && vm_is_finite(arm->piston_area_m2) &&
         arm->l_bc_m > 0 && arm->l_ac_m > 0 && arm->theta_min_rad <= arm->theta_max_rad && arm->piston_area_m2 > 0;
}

/* sin and cos of theta* = theta - offset (eq 4.2) at theta clamped to the range. */
static vm_status vm_arm_angle(const vm_arm* arm, vm_real theta_rad, vm_real* sin_t, vm_real* cos_t) {
  vm_status status = VM_OK;
  vm_real theta_star;
  if (!vm_is_finite(theta_rad)) {
    theta_rad = arm->theta_min_rad;
    status = VM_STATUS_NONFINITE_INPUT;
  } else if (theta_rad < arm->theta_min_rad || theta_rad > arm->theta_max_rad) {
    theta_rad = vm_clamp(theta_rad, arm->theta_min_rad, arm->theta_max_rad);
    status = VM_STATUS_CLAMPED;
  }
  theta_star = theta_rad - arm->theta_offset_rad;
  *sin_t = VM_SIN(theta_star);
  *cos_t = VM_COS(theta_star);
  return status;
}

/* eq 4.11 as the length of r_AB = r_AC + r_CB in the frame of Fig. 4.4. */
static vm_real vm_arm_length(const vm_arm* arm, vm_real sin_t, vm_real cos_t) {
  const vm_real horizontal = arm->l_bc_m * cos_t;
  const vm_real vertical = arm->l_bc_m * sin_t + arm->l_ac_m;
  return VM_SQRT(horizontal * horizontal + vertical * vertical);
}

vm_status vm_actuator_length_from_angle(const vm_arm* arm, vm_real theta_rad, vm_real* length_m) {
  vm_status status;
  vm_real sin_t, cos_t;
  if (length_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *length_m = 0;
  if (!vm_arm_usable(arm)) return VM_STATUS_INVALID_ARGUMENT;
  status = vm_arm_angle(arm, theta_rad, &sin_t, &cos_t);
  *length_m = vm_arm_length(arm, sin_t, cos_t);
  return status;
}

vm_status vm_actuator_velocity_from_angular_velocity(const vm_arm* arm, vm_real theta_rad, vm_real theta_dot_rad_per_s,
                                                     vm_real* velocity_m_per_s) {
  vm_status status;
  vm_real sin_t, cos_t, length, velocity;
  if (velocity_m_per_s == 0) return VM_STATUS_INVALID_ARGUMENT;
  *velocity_m_per_s = 0;
  if (!vm_arm_usable(arm)) return VM_STATUS_INVALID_ARGUMENT;
  if (!vm_is_finite(theta_dot_rad_per_s) || !vm_is_finite(theta_rad)) {
    return VM_STATUS_NONFINITE_INPUT;
  }
  status = vm_arm_angle(arm, theta_rad, &sin_t, &cos_t);
  length = vm_arm_length(arm, sin_t, cos_t);
  /* eq 4.17 with sin(alpha - theta*) = l_AC cos(theta*) / l_AB (law of sines, eq 4.20). */
  velocity = theta_dot_rad_per_s * arm->l_bc_m * arm->l_ac_m * cos_t / length;
  if (!vm_is_finite(velocity)) return status | VM_STATUS_CLAMPED;
  *velocity_m_per_s = velocity;
  return status;
}

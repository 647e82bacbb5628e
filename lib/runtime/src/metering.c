/* Bidirectional metering, thesis Fig. 5.7. */
#include "runtime/metering.h"

vm_status vm_spool_from_blank_flow(const vm_metering* metering, vm_real q_blank_m3_per_s,
                                   vm_real supply_Pa, vm_real blank_Pa, vm_real tank_Pa,
                                   vm_real* spool_m, vm_real* dp_Pa) {
  vm_status status;
  vm_real dp, opening;
  if (dp_Pa != 0) *dp_Pa = 0;
  if (spool_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *spool_m = 0;
  if (metering == 0 || !vm_is_finite(metering->meter_out_bias_m) ||
      !(metering->meter_out_bias_m >= 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  if (!vm_is_finite(q_blank_m3_per_s) || !vm_is_finite(supply_Pa) || !vm_is_finite(blank_Pa) ||
      !vm_is_finite(tank_Pa)) {
    return VM_STATUS_NONFINITE_INPUT;
  }
  if (q_blank_m3_per_s >= 0) {
    dp = supply_Pa - blank_Pa; /* meter-in: supply -> blank side */
    if (q_blank_m3_per_s == 0) {
      if (dp_Pa != 0) *dp_Pa = dp;
      return VM_OK; /* no flow wanted: spool at null, whatever the pressures */
    }
    status = vm_spool_from_flow(&metering->meter_in, q_blank_m3_per_s, dp, &opening, 0);
    if (status & (VM_STATUS_INVALID_ARGUMENT | VM_STATUS_DP_NONPOSITIVE)) opening = 0;
    *spool_m = opening;
  } else {
    dp = blank_Pa - tank_Pa; /* meter-out: blank side -> tank */
    status = vm_spool_from_flow(&metering->meter_out, -q_blank_m3_per_s, dp, &opening, 0);
    if (status & (VM_STATUS_INVALID_ARGUMENT | VM_STATUS_DP_NONPOSITIVE)) {
      opening = 0;
    } else {
      /* Deadzone bias of the meter-out side (Sec. 5.3), within the spool's travel. */
      opening += metering->meter_out_bias_m;
      if (opening > metering->meter_out.spool_max_m) {
        opening = metering->meter_out.spool_max_m;
        status |= VM_STATUS_CLAMPED;
      }
    }
    *spool_m = -opening;
  }
  if (dp_Pa != 0) *dp_Pa = dp;
  return status;
}

/* Bidirectional metering, thesis Fig. 5.7. */
#include "runtime/metering.h"

/* The signed spool position for flow magnitude q_abs (m^3/s, >= 0) on one edge: meter-in
 * (supply -> blank side) or meter-out (blank side -> tank, with the deadzone bias of Sec. 5.3).
 * q_abs = 0 gives the edge's opening start. Inputs already checked finite. */
static vm_status vm_edge_spool(const vm_metering* metering, int32_t meter_in, vm_real q_abs, vm_real supply_Pa,
                               vm_real blank_Pa, vm_real tank_Pa, vm_real* spool_m, vm_real* dp_Pa) {
  vm_status status;
  vm_real opening;
  if (meter_in) {
    *dp_Pa = supply_Pa - blank_Pa;
    status = vm_spool_from_flow(&metering->meter_in, q_abs, *dp_Pa, &opening, 0);
    if (status & (VM_STATUS_INVALID_ARGUMENT | VM_STATUS_DP_NONPOSITIVE)) opening = 0;
    *spool_m = opening;
    return status;
  }
  *dp_Pa = blank_Pa - tank_Pa;
  status = vm_spool_from_flow(&metering->meter_out, q_abs, *dp_Pa, &opening, 0);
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
  return status;
}

/* The checks both entry points share: VM_OK when the call may proceed. */
static vm_status vm_metering_inputs(const vm_metering* metering, vm_real q, vm_real supply_Pa, vm_real blank_Pa,
                                    vm_real tank_Pa) {
  if (metering == 0 || !vm_is_finite(metering->meter_out_bias_m) || !(metering->meter_out_bias_m >= 0)) {
    return VM_STATUS_INVALID_ARGUMENT;
  }
  if (!vm_is_finite(q) || !vm_is_finite(supply_Pa) || !vm_is_finite(blank_Pa) || !vm_is_finite(tank_Pa)) {
    return VM_STATUS_NONFINITE_INPUT;
  }
  return VM_OK;
}

vm_status vm_spool_from_blank_flow(const vm_metering* metering, vm_real q_blank_m3_per_s, vm_real supply_Pa,
                                   vm_real blank_Pa, vm_real tank_Pa, vm_real* spool_m, vm_real* dp_Pa) {
  vm_status status;
  vm_real dp = 0;
  if (dp_Pa != 0) *dp_Pa = 0;
  if (spool_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *spool_m = 0;
  status = vm_metering_inputs(metering, q_blank_m3_per_s, supply_Pa, blank_Pa, tank_Pa);
  if (status != VM_OK) return status;
  if (q_blank_m3_per_s == 0) {
    /* No flow wanted: spool at null, whatever the pressures; the meter-in drop reported. */
    if (dp_Pa != 0) *dp_Pa = supply_Pa - blank_Pa;
    return VM_OK;
  }
  status = vm_edge_spool(metering, q_blank_m3_per_s > 0, q_blank_m3_per_s > 0 ? q_blank_m3_per_s : -q_blank_m3_per_s,
                         supply_Pa, blank_Pa, tank_Pa, spool_m, &dp);
  if (dp_Pa != 0) *dp_Pa = dp;
  return status;
}

vm_status vm_spool_opening_start(const vm_metering* metering, int32_t meter_in, vm_real supply_Pa, vm_real blank_Pa,
                                 vm_real tank_Pa, vm_real* spool_m) {
  vm_status status;
  vm_real dp = 0;
  if (spool_m == 0) return VM_STATUS_INVALID_ARGUMENT;
  *spool_m = 0;
  status = vm_metering_inputs(metering, 0, supply_Pa, blank_Pa, tank_Pa);
  if (status != VM_OK) return status;
  status = vm_edge_spool(metering, meter_in != 0, 0, supply_Pa, blank_Pa, tank_Pa, spool_m, &dp);
  return status & ~VM_STATUS_OUT_OF_ZONE;
}

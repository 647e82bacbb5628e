/* Bidirectional metering (thesis Sec. 5.3, Fig. 5.7): one four-way valve meters oil into the
 * blank (piston) side of the actuator with positive spool (meter-in, supply -> blank) and out of
 * it with negative spool (meter-out, blank -> tank). The sign of the desired blank-side flow picks
 * the edge, its pressure drop and the sign of the spool command. The maps were measured on the
 * positive side, so the meter-out opening carries a small bias for the deadzone. */
#ifndef VM_RUNTIME_METERING_H
#define VM_RUNTIME_METERING_H

#include "runtime/types.h"
#include "runtime/valve_map.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vm_metering {
  vm_valve_map meter_in;    /* positive spool, dP = P_supply - P_blank */
  vm_valve_map meter_out;   /* negative spool (map in |x|), dP = P_blank - P_tank */
  vm_real meter_out_bias_m; /* >= 0, added to the meter-out opening (m) */
} vm_metering;

/* Spool command for a desired flow into the blank side.
 *   q_blank_m3_per_s  > 0 extends the actuator (meter-in), < 0 retracts it (meter-out) (m^3/s)
 *   supply_Pa, blank_Pa, tank_Pa  measured pressures (Pa)
 *   spool_m           out: signed spool position (m): +x_in, or -(x_out + bias) limited to
 *                     -meter_out.spool_max_m; 0 for q = 0 and for any invalid input
 *   dp_Pa             out (may be NULL): the pressure drop used (Pa), for the zone check
 * Status: that of vm_spool_from_flow on the chosen edge. */
vm_status vm_spool_from_blank_flow(const vm_metering* metering, vm_real q_blank_m3_per_s, vm_real supply_Pa,
                                   vm_real blank_Pa, vm_real tank_Pa, vm_real* spool_m, vm_real* dp_Pa);

/* Signed spool position where one edge's map starts to pass flow at the measured pressures: the
 * smallest opening of its monotone branch with Q(x, dP) >= 0 (where K(x, dP) of eq 3.8 crosses
 * zero, or spool_min_m when the map passes flow there already), +x for meter-in (meter_in != 0),
 * -(x + bias) limited to -meter_out.spool_max_m for meter-out. The limit of vm_spool_from_blank_flow
 * as the flow tends to 0 on that side.
 *   spool_m  out: as above; 0 for a pressure drop <= 0 (VM_STATUS_DP_NONPOSITIVE) and for any
 *            invalid input
 * Status: that of the inverse map, without VM_STATUS_OUT_OF_ZONE (no flow is asked for). */
vm_status vm_spool_opening_start(const vm_metering* metering, int32_t meter_in, vm_real supply_Pa, vm_real blank_Pa,
                                 vm_real tank_Pa, vm_real* spool_m);

#ifdef __cplusplus
}
#endif

#endif /* VM_RUNTIME_METERING_H */

// What the virtual rig is doing (truth) and what its instruments read, one sample of each.
// SI: s, V, m, Pa, m^3/s, rad, degC.
#pragma once

namespace valvemap::sim {

// The true (noise-free) state of the plant at one instant.
struct PlantState {
  double t_s = 0.0;
  double command_V = 0.0;          // voltage the controller applied
  double spool_m = 0.0;            // main-stage spool x
  double pilot_pressure_Pa = 0.0;  // primary-stage dP (spool-end pressure difference)
  double supply_Pa = 0.0;          // at the valve's P port
  double port_a_Pa = 0.0;          // at the valve's A port
  double port_b_Pa = 0.0;          // at the valve's B port
  double tank_Pa = 0.0;
  double meter_in_drop_Pa = 0.0;     // across the meter-in edge: ps - pa (x >= 0), ps - pb (x < 0)
  double valve_flow_m3_per_s = 0.0;  // out of port A at the valve (meter-in flow for x >= 0)
  // Through the two edges of port A at the valve, each positive in its own direction (the
  // spool_flow_law.h edges): P->A opens at x > 0 (meter-in), A->T at x < 0 (meter-out, the
  // blank side emptying). valve_flow = p_to_a - a_to_t.
  double p_to_a_m3_per_s = 0.0;
  double a_to_t_m3_per_s = 0.0;
  double tank_return_m3_per_s = 0.0;   // into the tank through A->T and B->T
  double metered_flow_m3_per_s = 0.0;  // where the flow meter sits (see Circuit)
  double cylinder_m = 0.0;             // cylinder extension y (0 when the arm is down)
  double angle_rad = 0.0;              // arm angle theta
  double temperature_degC = 0.0;
};

// One reading of every instrument (what a controller sees and a log holds).
struct SensorReadings {
  double t_s = 0.0;
  double spool_m = 0.0;            // LVDT
  double pilot_pressure_Pa = 0.0;  // two transducers on the spool ends, difference
  double supply_Pa = 0.0;
  double port_a_Pa = 0.0;
  double port_b_Pa = 0.0;
  double tank_Pa = 0.0;
  double meter_in_drop_Pa = 0.0;  // from the supply and port transducers
  double flow_m3_per_s = 0.0;     // flow meter
  double cylinder_m = 0.0;        // cylinder LVDT
  double angle_rad = 0.0;         // RVDT
  double temperature_degC = 0.0;  // thermocouple near the valve
};

}  // namespace valvemap::sim

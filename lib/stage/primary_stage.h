// Primary (jet-pipe) stage of the two-stage valve: command voltage V [V] -> differential
// activation pressure dP [Pa] on the main spool.
//   static gain law   K_p(Ps) = a Ps + b            [Pa/V]   (eq 2.17)
//   dynamics          dP/V = K_p / (tau s + 1)               (eq 2.19), optional dead time
// valid for |V| <= linear_range_V and Ps inside the tested supply range.
#pragma once

#include <string>

#include "stage/transfer_function.h"

namespace valvemap {

struct PrimaryStageModel {
  double slope_per_V = 0.0;      // a [1/V] (Pa of dP per Pa of supply, per volt)
  double offset_Pa_per_V = 0.0;  // b [Pa/V]
  double tau_s = 0.0;            // tau [s]
  double delay_s = 0.0;          // dead time [s]
  double linear_range_V = 0.0;   // |V| beyond which the stage saturates [V]
  double supply_min_Pa = 0.0;    // tested supply range [Pa]
  double supply_max_Pa = 0.0;

  // K_p(Ps) [Pa/V] (eq 2.17).
  double GainAt(double supply_Pa) const { return slope_per_V * supply_Pa + offset_Pa_per_V; }
  // Steady dP [Pa] for voltage V at supply Ps (eq 2.17; no saturation applied).
  double PressureFromVoltage(double voltage_V, double supply_Pa) const { return GainAt(supply_Pa) * voltage_V; }
  // K_p(Ps) gain_factor / (tau s + 1) [Pa/V] (eq 2.19); gain_factor is K_T for the valve plant.
  TransferFunction TransferFunctionAt(double supply_Pa, double gain_factor = 1.0) const;
};

// The thesis's primary stage (eqs 2.17, 2.19; stage/thesis_parameters.h).
PrimaryStageModel ThesisPrimaryStage();

}  // namespace valvemap

// The whole valve, command voltage V [V] -> spool position x [m] (eq 2.36, written with its
// units: the thesis prints K_p K_T / ((s + 200)(m s^2 + beta s + k)) and leaves A_p / tau_p
// implicit):
//   X/V = K_T(T) K_p(Ps) A_p / ((tau_p s + 1)(m s^2 + beta s + k))
// and the corner plants over a supply-pressure and temperature range (eqs 2.37-2.38): the
// fastest (highest gain) and slowest corner, for the controller design.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "stage/main_stage.h"
#include "stage/primary_stage.h"

namespace valvemap {

struct ValvePlant {
  PrimaryStageModel primary;
  MainStageModel main;

  // X/V [m/V] at supply Ps [Pa] with temperature factor K_T (eq 2.36).
  TransferFunction PositionFromVoltage(double supply_Pa, double temperature_factor) const;
};

struct CornerPlant {
  std::string name;  // "high" (fastest) or "low" (slowest)
  double supply_Pa = 0.0;
  double temperature_degC = 0.0;
  double temperature_factor = 0.0;  // K_T used
  TransferFunction g;               // X/V [m/V], denominator leading coefficient m (eq 2.37 form)
};

// The operating range the corners span.
struct OperatingRange {
  double supply_min_Pa = 0.0;
  double supply_max_Pa = 0.0;
  double temperature_min_degC = 0.0;
  double temperature_max_degC = 0.0;
  // K_T at the high and low corner when given rather than taken from the plant's factor (the
  // thesis's corner gains imply K_T values its eq 2.28 cannot produce: thesis_parameters.h).
  std::optional<double> high_temperature_factor;
  std::optional<double> low_temperature_factor;
};

// Corner plants at (Ps_max, T_max) ("high") and (Ps_min, T_min) ("low"), each scaled so the
// denominator reads (s + 1/tau_p)(m s^2 + beta s + k) as in eqs 2.37-2.38. K_T is the given
// override, else the plant's temperature factor, else 1 (no temperature dependence measured).
// kBadInput when a corner temperature is outside the range K_T was fitted on (never extrapolated).
Expected<std::vector<CornerPlant>> CornerPlants(const ValvePlant& plant, const OperatingRange& range);

// What a user gives instead of the tested range (`sysid step --stage valve`); each empty when
// not given.
struct OperatingRangeChoice {
  std::vector<double> supply_Pa;            // MIN,MAX [Pa]
  std::vector<double> temperature_degC;     // MIN,MAX [degC]
  std::vector<double> temperature_factors;  // K_T at HIGH,LOW (overrides the fitted factor)
};

// The corners' operating range: by default the supply pressures the primary stage was tested
// at and the temperatures the main stage was (its K_T's validity range, else the fitted runs'
// `run_temperatures_degC`, else 0 degC), each replaced by `choice` where given. kUsage naming
// the flag for a range that is not MIN,MAX with MIN <= MAX or K_T not HIGH,LOW.
Expected<OperatingRange> CornerOperatingRange(const ValvePlant& plant, const std::vector<double>& run_temperatures_degC,
                                              const OperatingRangeChoice& choice);

}  // namespace valvemap

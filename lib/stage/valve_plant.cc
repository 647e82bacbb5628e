#include "stage/valve_plant.h"

#include <algorithm>
#include <cstdio>

namespace valvemap {

TransferFunction ValvePlant::PositionFromVoltage(double supply_Pa, double temperature_factor) const {
  return Multiply(primary.TransferFunctionAt(supply_Pa, temperature_factor), main.PositionFromPressure());
}

Expected<std::vector<CornerPlant>> CornerPlants(const ValvePlant& plant, const OperatingRange& range) {
  if (range.supply_min_Pa > range.supply_max_Pa || range.temperature_min_degC > range.temperature_max_degC) {
    return BadInput("operating range: minimum above maximum");
  }
  std::vector<CornerPlant> corners;
  const struct {
    const char* name;
    double supply_Pa;
    double temperature_degC;
    std::optional<double> factor;
  } points[] = {{"high", range.supply_max_Pa, range.temperature_max_degC, range.high_temperature_factor},
                {"low", range.supply_min_Pa, range.temperature_min_degC, range.low_temperature_factor}};
  for (const auto& point : points) {
    double factor = 1.0;
    if (point.factor) {
      factor = *point.factor;
    } else if (plant.main.temperature_factor) {
      const std::optional<double> k_t = plant.main.temperature_factor->At(point.temperature_degC);
      if (!k_t) {
        char message[200];
        std::snprintf(message, sizeof message,
                      "temperature %.2f degC is outside the range K_T was fitted on (%.2f..%.2f degC); "
                      "K_T is never extrapolated",
                      point.temperature_degC, plant.main.temperature_factor->min_degC,
                      plant.main.temperature_factor->max_degC);
        return BadInput(message);
      }
      factor = *k_t;
    }
    TransferFunction g = plant.PositionFromVoltage(point.supply_Pa, factor);
    if (plant.primary.tau_s > 0.0) {  // (tau s + 1) -> (s + 1/tau), the eq 2.37 form
      for (double& c : g.numerator) c /= plant.primary.tau_s;
      for (double& c : g.denominator) c /= plant.primary.tau_s;
    }
    corners.push_back({point.name, point.supply_Pa, point.temperature_degC, factor, std::move(g)});
  }
  return corners;
}

Expected<OperatingRange> CornerOperatingRange(const ValvePlant& plant, const std::vector<double>& run_temperatures_degC,
                                              const OperatingRangeChoice& choice) {
  OperatingRange range{plant.primary.supply_min_Pa, plant.primary.supply_max_Pa, 0.0, 0.0, {}, {}};
  if (plant.main.temperature_factor) {
    range.temperature_min_degC = plant.main.temperature_factor->min_degC;
    range.temperature_max_degC = plant.main.temperature_factor->max_degC;
  } else if (!run_temperatures_degC.empty()) {
    range.temperature_min_degC = *std::min_element(run_temperatures_degC.begin(), run_temperatures_degC.end());
    range.temperature_max_degC = *std::max_element(run_temperatures_degC.begin(), run_temperatures_degC.end());
  }
  const auto ordered = [](const std::vector<double>& values) { return values.size() == 2 && values[0] <= values[1]; };
  if (!choice.supply_Pa.empty()) {
    if (!ordered(choice.supply_Pa)) return UsageError("--supply-range-pa: expected MIN,MAX with MIN <= MAX");
    range.supply_min_Pa = choice.supply_Pa[0];
    range.supply_max_Pa = choice.supply_Pa[1];
  }
  if (!choice.temperature_degC.empty()) {
    if (!ordered(choice.temperature_degC))
      return UsageError("--temperature-range-degc: expected MIN,MAX with MIN <= MAX");
    range.temperature_min_degC = choice.temperature_degC[0];
    range.temperature_max_degC = choice.temperature_degC[1];
  }
  if (!choice.temperature_factors.empty()) {
    if (choice.temperature_factors.size() != 2) return UsageError("--corner-kt: expected HIGH,LOW");
    range.high_temperature_factor = choice.temperature_factors[0];
    range.low_temperature_factor = choice.temperature_factors[1];
  }
  return range;
}

}  // namespace valvemap

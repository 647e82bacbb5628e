// Figures derived from a fitted process model (stage/process_fit.h), each with its standard error
// and 95 % interval by the delta method on the fit's covariance (signal/parameter_covariance.h):
//   dominant_pole_rad_s: the slowest pole's magnitude, 1/T for a real one, the natural frequency
//     1/Tw of the underdamped pair;
//   bandwidth_3db_hz, phase_90_hz: where G(j w) e^{-j w Td} has fallen 3 dB below its DC gain and
//     lags it by 90 degrees (crossing_frequencies.h), searched up to the Nyquist frequency.
// A figure the model does not have (no crossing below Nyquist) is absent; an error the data do
// not determine (the fit has no covariance) is empty.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stage/process_fit.h"

namespace valvemap {

struct DerivedFigure {
  std::string name;   // the document's, with its unit: "bandwidth_3db_hz"
  std::string label;  // as printed: "-3 dB frequency"
  std::string unit;   // as printed: "Hz"
  double value = 0.0;
  std::optional<double> standard_error;
  std::optional<double> half_width_95;  // t_{0.975}(dof) x standard error
};

// The figures above for a model fitted on records sampled every `ts_s` [s].
std::vector<DerivedFigure> ProcessModelFigures(const ProcessFit& fit, double ts_s);

// {"name": {"value": v, "standard_error": se | null, "ci95": [lo, hi] | null}, ...}
nlohmann::ordered_json DerivedFiguresJson(const std::vector<DerivedFigure>& figures);

}  // namespace valvemap

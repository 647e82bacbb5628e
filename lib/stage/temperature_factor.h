// Temperature factor K_T(T) on the primary-stage gain (eq 2.28 form):
//   K_T = c2 T^2 + c1 T + c0, T in degC, dimensionless.
// A fitted shape valid only inside the tested temperatures [min_degC, max_degC]: the thesis's
// own polynomial is negative outside 28.5-34.5 degC. Evaluation outside the range is refused.
#pragma once

#include <optional>
#include <span>

namespace valvemap {

struct TemperatureFactor {
  double c2_per_degC2 = 0.0;
  double c1_per_degC = 0.0;
  double c0 = 1.0;
  double min_degC = 0.0;  // validity range (the tested temperatures)
  double max_degC = 0.0;

  bool IsValidAt(double temperature_degC) const { return temperature_degC >= min_degC && temperature_degC <= max_degC; }
  // K_T(T) (eq 2.28 form), or nothing outside the validity range.
  std::optional<double> At(double temperature_degC) const;
};

// The thesis's K_T (eq 2.28) with the temperatures it was fitted to (28.6-30.2 degC).
TemperatureFactor ThesisTemperatureFactor();

// Least-squares polynomial through (T_i, K_T,i): degree 2 (eq 2.28) with three or more distinct
// temperatures, degree 1 with two, constant with one. Validity range = [min T_i, max T_i].
// Precondition: equal, non-empty sizes.
TemperatureFactor FitTemperatureFactor(std::span<const double> temperatures_degC, std::span<const double> factors);

}  // namespace valvemap

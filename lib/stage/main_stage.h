// Main stage (spool) of the two-stage valve: differential activation pressure dP [Pa] ->
// spool position x [m]:
//   m x'' + beta x' + k x = A_p dP                                  (eq 2.34)
//   X/dP = A_p / (m s^2 + beta s + k)  [m/Pa]                       (eq 2.35 with A_p)
// beta is the effective damping beta* = beta + 2 R A_p^2 (eq 2.33-2.34), which the thesis
// identifies from the step tests with m and k measured and fixed.
#pragma once

#include <complex>
#include <optional>

#include "stage/temperature_factor.h"
#include "stage/transfer_function.h"

namespace valvemap {

struct MainStageModel {
  double m_kg = 0.0;
  double beta_Ns_per_m = 0.0;
  double k_N_per_m = 0.0;
  double pilot_area_m2 = 0.0;  // A_p
  double spool_limit_m = 0.0;  // saturation |x| (0 when unknown)
  // Force threshold below which the spool does not move (stiction), when the tests showed one.
  std::optional<double> stiction_force_N;
  // K_T(T) on the primary gain, when runs at several temperatures were fitted (eq 2.28 form).
  std::optional<TemperatureFactor> temperature_factor;

  // X/dP [m/Pa] (eq 2.34).
  TransferFunction PositionFromPressure() const;
  // Poles of eq 2.34 [rad/s], slowest first.
  std::vector<std::complex<double>> Poles() const { return PositionFromPressure().Poles(); }
  // The slowest pole [rad/s] (thesis: about -0.2 rad/s, tau_m ~ 5 s).
  double DominantPole_rad_s() const;
};

// The thesis's main stage (eq 2.35: m = 0.2174 kg, beta* = 18165 N s/m, k = 3720 N/m,
// A_p = 2.54e-4 m^2) with K_T of eq 2.28.
MainStageModel ThesisMainStage();

}  // namespace valvemap

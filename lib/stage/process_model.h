// Continuous low-order process models, as engineers fit them to a whole hydraulic axis
// (the names follow the usual P1D / P2DZ / P2UD convention):
//   p1:  K / (T1 s + 1)
//   p2:  K / ((T1 s + 1)(T2 s + 1))          p2u: K / (Tw^2 s^2 + 2 zeta Tw s + 1)
//   p3:  K / ((T1 s + 1)(T2 s + 1)(T3 s + 1)) p3u: K / ((Tw^2 s^2 + 2 zeta Tw s + 1)(T3 s + 1))
// with an optional zero (Tz s + 1) in the numerator ('z') and dead time e^{-Td s} ('d'), plus an
// output offset y0: y = G u + y0. Time constants in seconds, gain in output unit per input unit.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "stage/response_fit.h"
#include "stage/transfer_function.h"

namespace valvemap {

struct ProcessModelSpec {
  int poles = 1;             // 1..3
  bool underdamped = false;  // a complex pair (poles >= 2)
  bool zero = false;
  bool delay = false;

  // "p2ud", "p1d", "p3z", ... (round trip with ProcessModelSpecFromString).
  std::string ToString() const;
  // Names of the parameter vector, in order: K, T1 | Tw zeta, T2, T3, Tz, Td, y0.
  std::vector<std::string> ParameterNames() const;
};

// Parses "p<1-3>[u][z][d]" (case-insensitive); kUsage error listing the accepted forms.
Expected<ProcessModelSpec> ProcessModelSpecFromString(const std::string& text);

struct ProcessModel {
  ProcessModelSpec spec;
  std::vector<double> parameters;  // in ParameterNames() order

  TransferFunction ToTransferFunction() const;
  double delay_s() const;
  double offset() const { return parameters.back(); }
  LtiResponse ToResponse() const { return {ToTransferFunction(), delay_s(), offset()}; }
};

// The response of a process model with `spec` at a parameter vector (used by the fitter).
LtiResponse ProcessResponse(const ProcessModelSpec& spec, std::span<const double> parameters);

}  // namespace valvemap

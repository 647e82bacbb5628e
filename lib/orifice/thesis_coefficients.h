// Numbers of the source thesis for the valve map (Ch. 3), in one place, SI (x m, dP Pa,
// Q m^3/s). The thesis prints them in these units (checked: the large-flow sets give 0..6e-4
// m^3/s over the recorded range).
#pragma once

#include <array>

namespace valvemap::thesis {

// Curve-fit route, eqs 3.6-3.7: m(x) = 4e-11 e^{-10762 x} + 2.14e-11,
// b(x) = 0.0023 e^{-8500 x} + 0.00061, as C1..C6 of eq 3.8 (thesis "S_curvefit", Sec. 3.2.3).
inline constexpr std::array<double, 6> kCurveFitCoefficients = {2.14e-11, 4e-11, -10762.0, 6.1e-4, 2.3e-3, -8500.0};

// Downhill-simplex result on the large-flow data, 0..6e-4 m^3/s ("S_optimized", Sec. 3.2.3).
inline constexpr std::array<double, 6> kOptimizedCoefficients = {2.0661e-11, 6.7309e-11, -11598.0,
                                                                 6.313e-4,   3.0e-3,     -12785.0};

// Simplex start for the six-coefficient fit ("S0", Sec. 3.2.3, before eq 3.11's mutations).
inline constexpr std::array<double, 6> kSimplexStart = {1.0, 1.0, -10000.0, 1.0, 1.0, -10000.0};

// Initial simplex: each vertex mutates one coefficient by 10 % (eq 3.11, lambda = sqrt(0.1)).
inline constexpr double kSimplexMutation = 0.1;

// 2-D toy problem, eq 3.10: Q = (C1 + e^{C2 x}) x sqrt(dP); optimum and start (Sec. 3.2.3).
inline constexpr std::array<double, 2> kToyOptimum = {0.8, -1000.0};
inline constexpr std::array<double, 2> kToyStart = {1.0, 3000.0};

// Spool range of the large-flow map: the exponents are set in 1/m, the spool saturates at
// +-4 mm (Sec. 2.2.3); the low-flow procedure steps 0.2..2.6 mm (Sec. 3.2.3).
inline constexpr double kSpoolSaturation_m = 4e-3;

// Oil density used in the thesis's flow-force estimate (App. A, eq A.8), kg/m^3.
inline constexpr double kOilDensity_kg_per_m3 = 912.0;

}  // namespace valvemap::thesis

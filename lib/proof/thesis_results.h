// The source thesis's closed-loop results (Sec. 2.3 spool steps, Sec. 5.5 LFFC), SI, each with
// where it comes from. The only place these figures are written: lib/proof compares its runs
// on the virtual rig with them. The controller's own numbers (reference models of eqs 2.39 and
// 5.11, control period) are in lib/design/thesis_controller.h.
#pragma once

#include <numbers>

namespace valvemap::thesis {

inline constexpr double kDegree_rad = std::numbers::pi / 180.0;

// Oil temperature the closed-loop runs default to: the rig's cooler set point (Sec. 2.2.2.1),
// where the primary-stage gain law was measured (K_T = 1); the thesis warmed up before its
// Ch. 5 tests.
inline constexpr double kClosedLoopOil_degC = 38.0;

// MRC spool steps (Sec. 2.3, Figs. 2.31-2.33): small/medium/large displacements between 1 and
// 2 mm at 3.45, 5.17 and 6.89 MPa; rise-time variation between the lowest and highest gain
// cases below 0.1 s, no overshoot, steady state ~98 % of the command.
inline constexpr double kMrcStepSupplies_Pa[] = {3.45e6, 5.17e6, 6.89e6};
inline constexpr double kMrcStepSmall_m = 1.0e-3;
inline constexpr double kMrcStepMedium_m = 1.5e-3;
inline constexpr double kMrcStepLarge_m = 2.0e-3;
inline constexpr double kMrcRiseTimeSpread_s = 0.1;
inline constexpr double kMrcOvershoot_pct = 0.0;
inline constexpr double kMrcSteadyStateRatio = 0.98;

// Constant angular velocity (Sec. 5.5.1, Figs. 5.9-5.14): +-0.1, 0.2, 0.3 rad/s over the full
// range of motion at 4.14, 4.83, 5.52, 6.21 MPa; velocity within 10 % mean %RSRE inside the
// zone of confidence (Fig. 5.14 is qualitative: no per-case figure is printed).
inline constexpr double kConstantVelocities_rad_s[] = {0.1, 0.2, 0.3};
inline constexpr double kConstantVelocitySupplies_Pa[] = {4.14e6, 4.83e6, 5.52e6, 6.21e6};
inline constexpr double kInZoneRsreBound_pct = 10.0;

// Sinusoidal velocity (Sec. 5.5.2, Figs. 5.16-5.23): position amplitude 0.15 rad (8.6 deg) at
// 0.1, 0.2, 0.3 Hz, Ps 5.17 MPa; mean %RSRE (near-null values and the initial transient
// excluded) 13.93, 3.67, 8.40 %; after a 30 s run the angle is off by ~1 deg (Fig. 5.22); the
// tip's vertical error stays below 6 cm (Fig. 5.23).
inline constexpr double kSinusoidAmplitude_rad = 0.15;
inline constexpr double kSinusoidSupply_Pa = 5.17e6;
inline constexpr double kSinusoidFrequencies_Hz[] = {0.1, 0.2, 0.3};
inline constexpr double kSinusoidMeanRsre_pct[] = {13.93, 3.67, 8.40};
inline constexpr double kSinusoidDuration_s = 30.0;
inline constexpr double kSinusoidDrift_rad = 1.0 * kDegree_rad;
inline constexpr double kSinusoidTipError_m = 0.06;

// Varying supply pressure (Sec. 5.5.3, Figs. 5.24-5.27): 0.1 and 0.2 rad/s with the supply
// varied by hand through the relief valve; errors up to 50 % with the reference model of
// eq 2.39, better with the faster one of eq 5.11.
inline constexpr double kVaryingSupplyVelocities_rad_s[] = {0.1, 0.2};
inline constexpr double kVaryingSupplyPeakRsre_pct = 50.0;

}  // namespace valvemap::thesis

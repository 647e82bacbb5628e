// The source thesis's controller numbers (Sec. 2.3 and Ch. 5), SI, each with where it comes from.
// This is the only place they are written (the valve's own numbers, including the corner plants
// of eqs 2.37-2.38, are in lib/stage/thesis_parameters.h).
#pragma once

namespace valvemap::thesis {

// Reference model (Sec. 2.3.0.1): a proportional loop around a mid-range plant of the corner
// plants' form, gain 6000, with P = 10000 V/m; dominant closed-loop pole -18.4 rad/s, settling
// time 0.218 s.
inline constexpr double kReferencePlantGain = 6000.0;
inline constexpr double kReferenceLoopGain_V_per_m = 10000.0;
inline constexpr double kReferenceDominantPole_rad_s = -18.4;
inline constexpr double kReferenceSettlingTime_s = 0.218;

// Reduced reference model as printed (eq 2.39): 3003 / (s^2 + 200.36 s + 3341.52). Its
// numerator contradicts the ~98 % steady state of the text; the DC gain of the full loop,
// 6e7 / 6.0744e7 = 0.988, gives ~3303 (digest, "Model reference spool controller").
inline constexpr double kReducedNumeratorPrinted = 3003.0;
inline constexpr double kReducedDenominatorPrinted[] = {1.0, 200.36, 3341.52};

// Faster reference model used for varying supply pressure (eq 5.11): 7840 / (s^2 + 200.36 s + 8000).
inline constexpr double kFastReferenceNumerator = 7840.0;
inline constexpr double kFastReferenceDenominator[] = {1.0, 200.36, 8000.0};

// Control period of the real-time implementation (Sec. 2.3 and eq 5.10).
inline constexpr double kControlPeriod_s = 1e-3;

// First-order inverse-map solver (Sec. 5.3, eqs 5.5-5.10): gain K_s [Pa^0.5/m^2], stable up to
// 2e6; sized so that the first step at the zone's largest Q/sqrt(dP) (3e-4 m^3/s at 0.5 MPa)
// moves the spool 0.5 mm (eq 5.10); slowest case 8e-5 m^3/s at 3.5 MPa converges in 12 ms.
inline constexpr double kFirstOrderSolverGain = 1.18e6;
inline constexpr double kFirstOrderSolverStableGain = 2.0e6;
inline constexpr double kFirstOrderHighKFlow_m3_per_s = 3e-4;
inline constexpr double kFirstOrderHighKDrop_Pa = 0.5e6;
inline constexpr double kFirstOrderFirstStep_m = 0.5e-3;
inline constexpr double kFirstOrderLowKFlow_m3_per_s = 8e-5;
inline constexpr double kFirstOrderLowKDrop_Pa = 3.5e6;
inline constexpr double kFirstOrderLowKConvergence_s = 0.012;

}  // namespace valvemap::thesis

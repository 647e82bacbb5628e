// The source thesis's valve numbers (Parker EHD31, Ch. 2; ../shared/reference/thesis-digest.md),
// in SI, each with the equation it comes from. This is the only place they are written: tests,
// defaults and the corner-plant check read them from here.
#pragma once

namespace valvemap::thesis {

// Primary stage static gain law K_p = a Ps + b (eq 2.17, printed in MPa/V with Ps in MPa:
// dP/V = 1.58e-2 Ps + 0.123). Eq 2.22 prints 1.28e-2 for the same slope; eq 2.17 is used here.
inline constexpr double kPrimaryGainSlope_per_V = 1.58e-2;     // a [Pa/(Pa V)] = [1/V]
inline constexpr double kPrimaryGainOffset_Pa_per_V = 1.23e5;  // b [Pa/V]
inline constexpr double kPrimaryLinearRange_V = 3.0;           // linear for |V| <= 3 V (Sec. 2.2.1)

// Primary stage time constant (eq 2.19, pole -200 rad/s).
inline constexpr double kPrimaryTimeConstant_s = 0.005;

// Main stage (eqs 2.34-2.35): m x'' + beta* x' + k x = A_p dP.
inline constexpr double kSpoolMass_kg = 0.2174;
inline constexpr double kSpringRate_N_per_m = 3720.0;
inline constexpr double kEffectiveDamping_Ns_per_m = 18165.0;  // beta* of eq 2.35
inline constexpr double kPilotArea_m2 = 2.54e-4;               // A_p
inline constexpr double kDominantPole_rad_s = -0.2;            // tau_m ~ 5 s (Sec. 2.2.3)

// Temperature factor on the primary gain (eq 2.28), T in degC. As printed it is positive only
// between about 28.5 and 34.5 degC; it is a fitted shape, valid inside the tested range only.
inline constexpr double kTemperatureFactorC2_per_degC2 = -0.055;
inline constexpr double kTemperatureFactorC1_per_degC = 3.466;
inline constexpr double kTemperatureFactorC0 = -54.091;
// The main-stage step tests the factor was fitted to (Sec. 2.2.3, Fig. 2.26).
inline constexpr double kMainStepTemperatures_degC[] = {28.6, 29.4, 30.2};

// Corner plants (eqs 2.37-2.38): G = K / (0.2174 s^3 + 1.821e4 s^2 + 3.637e6 s + 7.44e5).
inline constexpr double kCornerDenominator[] = {0.2174, 1.821e4, 3.637e6, 7.44e5};
inline constexpr double kHighCornerGain_m_per_V_s3 = 15730.0;  // Ps 10.3 MPa, 36 degC
inline constexpr double kLowCornerGain_m_per_V_s3 = 3003.0;    // Ps 3.4 MPa, 29 degC
inline constexpr double kHighCornerSupply_Pa = 10.3e6;
inline constexpr double kLowCornerSupply_Pa = 3.4e6;
inline constexpr double kHighCornerTemperature_degC = 36.0;
inline constexpr double kLowCornerTemperature_degC = 29.0;
// The spool tests' supplies (Sec. 2.2.1: 3.45 to 6.89 MPa), the range the bundled pipeline's
// corner plants span (data/pipeline.toml's corner_supply_range_Pa).
inline constexpr double kSpoolTestSupplyRange_Pa[] = {3.45e6, 6.89e6};

}  // namespace valvemap::thesis

namespace valvemap::thesis {

// K_T implied by a printed corner gain: K = K_T K_p(Ps) A_p / tau_p (eq 2.36 with its units).
// The thesis's corners imply K_T = 1.084 at 36 degC and 0.335 at 29 degC, while eq 2.28 gives
// -0.595 and 0.168 there: its corner gains do not follow from its own K_T (digest: treat K_T as
// valid only inside the tested range). The corner check takes these implied values as input.
constexpr double ImpliedCornerTemperatureFactor(double corner_gain, double supply_Pa) {
  return corner_gain * kPrimaryTimeConstant_s /
         ((kPrimaryGainSlope_per_V * supply_Pa + kPrimaryGainOffset_Pa_per_V) * kPilotArea_m2);
}

}  // namespace valvemap::thesis

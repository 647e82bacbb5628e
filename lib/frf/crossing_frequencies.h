// The two figures a valve datasheet gives for its Bode plot (ISO 10770-1): the frequency where
// the amplitude ratio has fallen 3 dB below its low-frequency value, and the frequency where the
// phase lag reaches 90 degrees. From an H1 estimate they are interpolated linearly in log
// frequency between the two reliable grid points that bracket the level (the first crossing
// going up in frequency), with a 1-sigma uncertainty propagated from the points' random errors
// (welch_estimate.h: sigma of 20 log10 |H| = 20 / ln 10 eps dB, of the phase eps rad) through
// the interpolation. From a model G(s) e^{-Td s} they are solved exactly (bisection).
// Reference of the estimate: the first reliable point (magnitude; the phase is taken relative to
// the multiple of 180 degrees nearest to it, so an inverting output lags from 180 degrees); of a
// model: its DC gain and the phase of its sign.
#pragma once

#include <numbers>

#include "frf/welch_estimate.h"
#include "stage/transfer_function.h"

namespace valvemap {

inline constexpr double kRadian_deg = 180.0 / std::numbers::pi;  // [deg/rad]

struct CrossingFrequency {
  bool found = false;
  double f_hz = 0.0;
  double se_hz = 0.0;  // 1 sigma (0 for a model)
};

struct CrossingFigures {
  CrossingFrequency bandwidth_3db;  // amplitude 3 dB below the reference
  CrossingFrequency phase_90;       // phase lag 90 degrees
};

// "-3 dB" is the half-power point, |H| = 1/sqrt(2) of the reference: 10 log10 2 dB.
inline constexpr double kBandwidthDrop_dB = 3.0102999566398121;
inline constexpr double kPhaseLag_deg = 90.0;

// From the reliable points of `estimate`; not found when fewer than two are reliable or the
// level is not crossed between reliable points.
CrossingFigures EstimateCrossings(const FrequencyResponseEstimate& estimate);

// The phase of a point relative to the estimate's low-frequency reference [rad] (see above);
// the grid's phase shifted by the same multiple of 2 pi / 2 for every point.
double ReferencePhase_rad(const FrequencyResponseEstimate& estimate);

// Of a stable model G(s) e^{-delay s}, searched over [f_min_hz, f_max_hz]. Precondition: g has
// a finite, non-zero DC gain.
CrossingFigures ModelCrossings(const TransferFunction& g, double delay_s, double f_min_hz, double f_max_hz);

// G(j 2 pi f) e^{-j 2 pi f delay}.
std::complex<double> ModelResponse(const TransferFunction& g, double delay_s, double f_hz);

}  // namespace valvemap

// Derivative of a sampled signal as a centred least-squares slope (a first-order Savitzky-Golay
// derivative): over a window of 2 h + 1 samples, the slope of the best line through the readings.
// No lag (centred), exact on straight lines, gain 1 - (w T)^2 / 10 + ... at angular frequency w
// for a window of length T, so a 0.2 s window reads a 0.3 Hz sinusoid 0.35 % low; white noise
// sigma on the readings becomes sigma sqrt(12 / (N (N^2 - 1))) / dt in the slope.
#pragma once

#include <span>
#include <vector>

namespace valvemap {

// d value / dt [unit/s] at every sample of `values`, sampled every `period_s`, with the centred
// slope over `half_window` samples each side (shrinking symmetrically near the ends; the first
// and last samples use one neighbour). Precondition: values.size() >= 2, half_window >= 1.
std::vector<double> CentredSlope(std::span<const double> values, double period_s, int half_window);

}  // namespace valvemap

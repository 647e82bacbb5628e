// Angular velocity of the arm from its RVDT, as the LFFC results are judged (thesis Sec. 5.5:
// measured angular velocity against the desired one). The thesis does not state its
// differentiator; this one is a centred least-squares slope (a first-order Savitzky-Golay
// derivative): over a window of 2 h + 1 samples, the slope of the best line through the angle
// readings. No lag (centred), exact on straight lines, gain 1 - (w T)^2 / 10 + ... at angular
// frequency w for a window of length T, so a 0.2 s window reads a 0.3 Hz sinusoid 0.35 % low;
// the RVDT's white noise sigma becomes sigma sqrt(12 / (N (N^2 - 1))) / dt in the slope.
#pragma once

#include <span>
#include <vector>

namespace valvemap::proof {

// Half window used for the LFFC figures [s]: 0.2 s windows, 1.1e-3 rad/s of noise from the
// default rig's 0.05 deg RVDT at 1 kHz (1.1 % of the slowest 0.1 rad/s case).
inline constexpr double kVelocityHalfWindow_s = 0.1;

// d angle / dt [rad/s] at every sample of `angle_rad`, sampled every `period_s`, with the
// centred slope over `half_window` samples each side (shrinking symmetrically near the ends; the
// first and last samples use one neighbour). Precondition: angle_rad.size() >= 2, half_window >= 1.
std::vector<double> CentredSlope(std::span<const double> angle_rad, double period_s, int half_window);

}  // namespace valvemap::proof

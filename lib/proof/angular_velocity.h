// Angular velocity of the arm from its RVDT, as the LFFC results are judged (thesis Sec. 5.5:
// measured angular velocity against the desired one). The thesis does not state its
// differentiator; this one is the centred least-squares slope of signal/centred_slope.h.
#pragma once

#include "signal/centred_slope.h"

namespace valvemap::proof {

// Half window used for the LFFC figures [s]: 0.2 s windows, 1.1e-3 rad/s of noise from the
// default rig's 0.05 deg RVDT at 1 kHz (1.1 % of the slowest 0.1 rad/s case).
inline constexpr double kVelocityHalfWindow_s = 0.1;

}  // namespace valvemap::proof

// White-noise level of a sampled position (an LVDT reading) estimated from the data alone, from
// its second differences: d2_k = x_{k+1} - 2 x_k + x_{k-1} cancels a straight line exactly and
// leaves a smooth motion's curvature x'' dt^2, negligible at rig sample rates, while white
// noise sigma (quantisation included: a step q adds about q^2 / 12 to sigma^2) gives d2 a
// variance of 6 sigma^2. So
//   sigma^2 = mean(d2^2) / 6   over the d2 within 5 robust standard deviations of zero,
// the robust deviation being 1.4826 median|d2| (1.4826 = 1 / median|N(0, 1)|). The clip ignores
// the few large d2 at stops and reversals; the mean of squares, unlike the median alone, is not
// rounded to the quantiser's steps. When most d2 are exactly zero (a coarse quantiser) nothing
// is clipped.
#pragma once

#include <span>

namespace valvemap {

// sigma [unit of `position`] of the white noise on `position`; 0 for fewer than 3 samples or an
// exactly straight record.
double EstimatePositionNoise(std::span<const double> position);

}  // namespace valvemap

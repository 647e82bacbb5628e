// Which samples of an estimated velocity can be trusted as motion. A centred window of
// N = 2 h + 1 samples (signal/velocity_window.h) reads the motion correctly only where the
// motion is smooth across the whole window:
//   - record ends: the first and last h samples, whose window is truncated (more noise);
//   - stops, stroke ends and reversals: a sample is still when |v| <= 3 x the velocity noise
//     (the direction is then not known), and a reversal is a sign change between two moving
//     samples. Every sample within one window length (N samples, N dt seconds) of a still
//     sample or a reversal is dropped with it: its window reaches into the event or the
//     estimate there is already pulled by it.
// A moving stretch shorter than two windows between events therefore leaves nothing, which also
// removes noise excursions above the threshold in a record at rest.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace valvemap {

inline constexpr double kStillVelocitySigmas = 3.0;  // |v| <= this x the velocity noise: still

struct MotionMargins {
  std::vector<bool> keep;          // one per sample
  std::size_t dropped_ends = 0;    // within h samples of the record's first or last sample
  std::size_t dropped_events = 0;  // still, or within a window of a still sample or reversal
};

// The samples of `velocity` (any unit) to keep, for a window of half width `half_window` >= 1
// whose velocity noise is `velocity_noise` (same unit, >= 0).
MotionMargins TrustedMotion(std::span<const double> velocity, double velocity_noise, int half_window);

}  // namespace valvemap

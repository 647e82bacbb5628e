// One recording prepared for the zone: its samples on the model's branch with the flow the
// valve map estimates for them, and whether it is a static or a time-varying (dynamic) test.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"
#include "orifice/modified_orifice.h"

namespace valvemap {

// A recording is static when windows of held spool position (signal/steady_window.h
// HeldSpoolSamples, default x tolerance, any pressure drop: the samples valvemap fit
// --held-spool takes) cover at least this fraction of its samples: the thesis's
// fixed-spool, variable-pressure tests (Sec. 3.3.1). Otherwise it is dynamic, like the
// sinusoidal tracking tests (Sec. 3.3.2). A recording without time column is static.
inline constexpr double kStaticWindowCoverage = 0.5;

struct ZoneRun {
  std::string source;
  bool dynamic = false;
  // Every sample, in branch coordinates (x >= 0, dp, q >= 0 as the model sees them; 0 for
  // samples on the other branch, with dp <= 0 or with x = 0, which `usable` marks false).
  std::vector<double> t_s;  // empty when the recording has no time column (static)
  std::vector<double> x_m;
  std::vector<double> dp_Pa;
  std::vector<double> q_measured_m3_per_s;
  std::vector<double> q_estimated_m3_per_s;  // eq 3.8 at (x, dp)
  std::vector<bool> usable;
  std::size_t unusable = 0;  // off the branch, dp <= 0 or q = 0
  // Static runs: usable samples outside the held-spool windows (the spool moving to its
  // position, the transient after the start), left out of the map like the thesis's "initial
  // transient phase" (Sec. 3.3.1); `usable` is false for them.
  std::size_t not_held = 0;

  std::size_t size() const { return x_m.size(); }
};

// Prepares `recording` (roles x, dp and q; t for the dynamic check) for `model`: a sample is
// usable when it lies on the model's branch (x > 0 for positive, x < 0 for negative, x != 0 for
// mirrored), dp > 0 and q != 0 (eq 3.15 divides by the measured flow); flows are taken as
// magnitudes. kBadInput error "<file>: expected columns for roles x, dp (or p1 and p2) and q" or
// "<file>: no usable sample ..." otherwise.
Expected<ZoneRun> MakeZoneRun(const Recording& recording, const ModifiedOrifice& model);

}  // namespace valvemap

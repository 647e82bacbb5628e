// Steady-window detection: the held operating conditions of a static-flow recording (thesis
// Sec. 3.2.1: each load-pressure increment held >= 10 s and time-averaged; Sec. 3.2.3: "time
// averaged in the steady state portion of each run").
//
// A window is a run of consecutive samples whose spool position x and pressure drop dP stay
// within a tolerance of the window's running mean. A sample out of tolerance ends the window
// only when `confirm_samples` consecutive samples are out (a single sensor spike does not split
// a held condition; the spike itself is left out of the statistics). The leading
// `settle_fraction` of each window (the transient after the step) is dropped; windows shorter
// than `min_duration_s` or with fewer than `min_samples` averaged samples are discarded.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "base/error.h"

namespace valvemap {

struct SteadyWindowOptions {
  double x_tolerance_m = 1e-5;      // 10 um: held spool, LVDT noise well below
  double dp_tolerance_Pa = 5e4;     // absolute floor, 0.05 MPa (above the 0.034 MPa spread, Sec. 2.2.1)
  double dp_tolerance_rel = 0.03;   // relative to the window's mean dP
  double min_duration_s = 2.0;      // the thesis held >= 10 s; 2 s accepts shorter holds
  std::size_t min_samples = 10;     // averaged samples needed for a spread
  double settle_fraction = 0.2;     // leading part of a window dropped as transient
  std::size_t confirm_samples = 3;  // consecutive out-of-tolerance samples that end a window

  // kUsage error naming the first bad field.
  Expected<void> Validate() const;
};

// One held operating condition: means and sample standard deviations (n - 1) of the averaged
// samples [begin, end) (indices into the recording).
struct SteadyWindow {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t count = 0;  // samples averaged (out-of-tolerance spikes excluded)
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  double x_mean_m = 0.0, x_spread_m = 0.0;
  double dp_mean_Pa = 0.0, dp_spread_Pa = 0.0;
  double q_mean_m3_per_s = 0.0, q_spread_m3_per_s = 0.0;
};

// Finds the steady windows of a recording, in time order. All spans have the same length
// (programmer error otherwise); t strictly increasing (the reader guarantees it).
std::vector<SteadyWindow> FindSteadyWindows(std::span<const double> t_s, std::span<const double> x_m,
                                            std::span<const double> dp_Pa, std::span<const double> q_m3_per_s,
                                            const SteadyWindowOptions& options);

// A held spool (HeldSpoolSamples): the LVDT within the x tolerance for at least this long [s]
// and this many samples. Shorter than a steady window's 2 s: the low-flow test's larger openings
// hold the spool for 1-2 s while the arm crosses its range, and those holds are operating points.
inline constexpr double kHeldSpoolMinimum_s = 0.5;
inline constexpr std::size_t kHeldSpoolMinimumSamples = 3;

// The samples inside windows of held spool position at any pressure drop: the thesis's static
// tests hold x while the load varies (Sec. 3.3.1, "fixed spool displacement and variable
// pressure"). `spool` gives the spool tolerance and the confirmation count; the hold is
// kHeldSpoolMinimum_s and kHeldSpoolMinimumSamples, and its pressure-drop tolerance and
// settling fraction are not used. The one rule of valvemap fit --held-spool and of the zone's
// static runs (zone/zone_run.h).
std::vector<bool> HeldSpoolSamples(std::span<const double> t_s, std::span<const double> x_m,
                                   std::span<const double> dp_Pa, std::span<const double> q_m3_per_s,
                                   SteadyWindowOptions spool);

}  // namespace valvemap

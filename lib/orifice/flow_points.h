// The operating points a valve map is fitted to: from static-flow recordings, either the
// steady-window means (default, as the thesis time-averaged each held condition) or every
// sample (--samples). SI: x m (>= 0, the opening on the chosen branch), dP Pa, Q m^3/s.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"
#include "orifice/modified_orifice.h"
#include "signal/steady_window.h"

namespace valvemap {

struct FlowPoints {
  std::vector<double> x_m;
  std::vector<double> dp_Pa;
  std::vector<double> q_m3_per_s;
  // Standard error of each point's flow (window spread / sqrt(count)) and the samples behind
  // each point: both empty while every point is a single sample (--samples: 16 bytes a point
  // not written), else one per point. Read them through q_sem() and samples().
  std::vector<double> q_sem_m3_per_s;
  std::vector<std::size_t> count;

  std::size_t size() const { return x_m.size(); }
  double q_sem(std::size_t i) const { return q_sem_m3_per_s.empty() ? 0.0 : q_sem_m3_per_s[i]; }
  std::size_t samples(std::size_t i) const { return count.empty() ? 1 : count[i]; }
  void Reserve(std::size_t n);
  void Add(double x, double dp, double q, double q_sem, std::size_t samples);
  void AddSample(double x, double dp, double q);  // one sample: standard error 0, count 1
};

struct FlowPointOptions {
  bool samples = false;  // every sample instead of steady-window means
  // With `samples`: only the samples while the spool is held (signal/steady_window.h
  // HeldSpoolSamples: the window x tolerance for kHeldSpoolMinimum_s, any dP), so
  // the spool's travel to its position, where the flow lags the opening, is left out.
  bool held_spool = false;
  std::optional<OrificeBranch> branch;  // required when the data has x < 0
  SteadyWindowOptions windows;
  // Why a row can read Q = 0, for the warning: a meter below its resolution (thesis Fig. 3.3
  // note), or a sample the flow from displacement dropped (orifice/displacement_flow.h).
  std::string zero_flow_reason = "at or below the meter's resolution";

  // kUsage error naming the bad field (of windows).
  Expected<void> Validate() const { return windows.Validate(); }
};

// What was taken from one file, for the report.
struct FlowPointSource {
  std::string file;
  std::size_t rows = 0;            // samples read
  std::size_t windows = 0;         // steady windows found (0 with --samples)
  std::size_t points = 0;          // points contributed
  std::size_t dropped_dp = 0;      // rows with dP <= 0 (dropped, warned)
  std::size_t dropped_branch = 0;  // rows with a closed spool or Q = 0, plus fitted samples on
                                   // the other branch, plus (held_spool) samples while the
                                   // spool moved (dropped)
};

// Appends the points of `recording` (needs roles x, q and dp, the reader derives dp from p1/p2;
// t for windows). Rows are usable with an open spool (|x| > windows.x_tolerance_m: readings
// within the LVDT noise of zero are a closed spool), a flow reading (Q != 0) and dP > 0; the
// others are dropped with a warning. The samples fitted are every usable row (`samples`) or
// those of the steady windows found among them: only they are checked. Bad input (kBadInput,
// "file:line:column: expected ...", at the offending cell): a fitted sample at x < 0 without
// a branch, Q < 0 at x > 0, both flow signs on the x < 0 side. Warnings (dropped rows, a file
// with no usable point) are appended to `warnings`.
Expected<FlowPointSource> AppendFlowPoints(const Recording& recording, const FlowPointOptions& options,
                                           FlowPoints* points, std::vector<std::string>* warnings);
// The same, consuming the recording: where its rows become the points as read (`samples`,
// every row fitted, none at x < 0, no earlier points), its x, dp and q columns move into the
// points instead of being copied (on 1e6 rows 24 MB fewer written, and of the peak memory).
// The recording is left for destruction only.
Expected<FlowPointSource> AppendFlowPoints(Recording&& recording, const FlowPointOptions& options, FlowPoints* points,
                                           std::vector<std::string>* warnings);

}  // namespace valvemap

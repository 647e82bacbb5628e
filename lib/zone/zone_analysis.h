// The whole zone-of-confidence analysis of the zone acceptance over a set of recordings:
//  - the map and zone from the static runs (zone_map.h), on the chosen axes;
//  - each static run's operating range as a rectangle, pass/fail (thesis Fig. 3.22);
//  - the dynamic check of each time-varying run (Sec. 3.3.2): the delay between estimated and
//    measured flow by cross-correlation (signal/delay_estimate.h), removed; then mean and
//    standard deviation of %RSRE over the samples inside the zone (thesis: 8.7 % +- 6.1 % at
//    0.16 Hz and 4.14 MPa).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "signal/delay_estimate.h"
#include "zone/zone_map.h"
#include "zone/zone_options.h"
#include "zone/zone_run.h"

namespace valvemap {

// Each sample's %RSRE (eq 3.15) enters the statistics capped at this value [%]. Past 100 % the
// estimate is off by more than the flow itself, and how far past no longer matters; uncapped,
// one absurd sample (a flow-meter spike where the true flow is near zero, a map evaluated far
// outside its fitted domain: 1e10 % has been seen on the virtual rig) would decide the mean of
// a cell of hundreds. A capped sample moves a cell of n samples' mean by at most 100 / n %.
inline constexpr double kMaxSampleRsrePercent = 100.0;

// A static run's operating range is the 1st to 99th percentile of its mapped samples on each
// axis: the range it held, without the rare flow-meter spike (the virtual rig's meter spikes
// once in 2000 samples) stretching the rectangle.
inline constexpr double kRunRangeLow = 0.01;
inline constexpr double kRunRangeHigh = 0.99;

// A static run's operating range and verdict.
struct RunCheck {
  std::string source;
  std::array<double, 2> min{};  // SI, the map's axes: kRunRangeLow percentile
  std::array<double, 2> max{};  // kRunRangeHigh percentile
  std::size_t samples = 0;
  double mean_percent = 0.0;  // mean %RSRE over the run's samples
  double p95_percent = 0.0;
  bool pass = false;  // the statistic chosen in the options <= threshold
};

// A dynamic run's check against the zone.
struct DynamicCheck {
  std::string source;
  DelayEstimate delay;
  std::size_t samples_in_zone = 0;     // aligned samples whose operating point is in the zone
  std::optional<double> mean_percent;  // over those samples; none when there are none
  std::optional<double> std_percent;   // sample standard deviation (n - 1), >= 2 samples
  bool pass = false;                   // mean <= threshold
};

struct ZoneAnalysis {
  ZoneOptions options;
  ZoneMap map;
  std::vector<RunCheck> runs;        // static runs with at least one mapped sample
  std::vector<std::string> skipped;  // static runs with none (every usable sample while the
                                     // spool moved): no rectangle, no verdict
  std::vector<DynamicCheck> dynamic;

  // Median of the dynamic runs' delays [s]; nullopt without dynamic runs.
  std::optional<double> MedianDelay() const;
};

// The operating point of a sample on the map's axes: (dp, q) or (x, dp), SI.
std::array<double, 2> ZonePoint(ZoneAxes axes, double x_m, double dp_Pa, double q_m3_per_s);

// Runs the analysis. kBadInput error when no run is static ("expected at least one static
// recording (held spool and pressure) to map the zone; all N are time-varying"), or when a
// dynamic run cannot be delay-estimated (non-uniform sampling, too short, no time column).
// options must be valid.
Expected<ZoneAnalysis> AnalyseZone(const std::vector<ZoneRun>& runs, const ZoneOptions& options);

}  // namespace valvemap

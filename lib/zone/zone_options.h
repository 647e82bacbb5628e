// Options of a zone-of-confidence map (thesis Sec. 3.3): which axes, how fine, how strict.
#pragma once

#include <cstddef>
#include <string>

#include "base/error.h"

namespace valvemap {

// The plane the zone lives in (the zone acceptance: --axes dp,q | x,dp). dp,q is the thesis's Fig. 3.23.
enum class ZoneAxes {
  kPressureFlow,   // "dp,q": pressure drop dp [Pa] across, flow q [m^3/s] up
  kSpoolPressure,  // "x,dp": spool opening x [m] across, pressure drop dp [Pa] up
};
std::string ToString(ZoneAxes axes);
// kUsage error "expected --axes dp,q or x,dp, got \"...\"".
Expected<ZoneAxes> ZoneAxesFromString(const std::string& text);

// The per-cell statistic compared with the threshold (the zone acceptance: mean, option 95th percentile).
enum class ZoneStatistic { kMean, kP95 };
std::string ToString(ZoneStatistic statistic);  // "mean" | "p95"
Expected<ZoneStatistic> ZoneStatisticFromString(const std::string& text);

// Thesis Sec. 3.3.1: "A %RSRE of 10% was chosen to be the maximum acceptable value".
inline constexpr double kThesisRsreThresholdPercent = 10.0;

struct ZoneOptions {
  double threshold_percent = kThesisRsreThresholdPercent;
  ZoneStatistic statistic = ZoneStatistic::kMean;
  ZoneAxes axes = ZoneAxes::kPressureFlow;
  int grid_x = 20;             // cells across (first axis)
  int grid_y = 20;             // cells up (second axis)
  std::size_t min_count = 20;  // fewer samples in a cell: "no data", never in the zone
  // Cleaning (zone_shape.h, CleanCellMask): parts of the zone with fewer cells, surrounded by
  // bad cells, are specks and removed; enclosed holes of at most this many cells with data in every
  // cell are filled (a hole of no-data cells is never filled: no data is never good).
  int min_part_cells = 2;
  int max_hole_cells = 2;
  // Largest |delay| searched in the dynamic check [s].
  double max_delay_s = 0.5;

  // kUsage error naming the first bad field (threshold > 0, grid >= 2 x 2, min_count >= 1, ...).
  Expected<void> Validate() const;
};

// "NxM" -> grid_x = N, grid_y = M; kUsage error "expected --grid NxM (e.g. 20x20), got ...".
Expected<void> ParseGrid(const std::string& text, ZoneOptions* options);

}  // namespace valvemap

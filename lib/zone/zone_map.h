// The binned %RSRE map and the zone of confidence it gives (thesis Sec. 3.3.1, the zone acceptance):
// samples binned over two axes, per cell the count, mean and 95th percentile of %RSRE; cells
// with fewer than min_count samples are "no data"; the zone is the cells whose statistic is
// within the threshold, cleaned, with its boundary polygons and largest rectangle.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "zone/bin_axis.h"
#include "zone/zone_options.h"
#include "zone/zone_shape.h"

namespace valvemap {

enum class CellState {
  kNoData,  // fewer than min_count samples: never good
  kGood,    // statistic <= threshold
  kBad,     // statistic > threshold
};
std::string ToString(CellState state);  // "no-data" | "good" | "bad"

struct ZoneCell {
  std::size_t count = 0;
  double mean_percent = 0.0;  // mean %RSRE of the cell's samples (0 when count == 0)
  double p95_percent = 0.0;   // 95th percentile (nearest rank) of %RSRE (0 when count == 0)
  CellState state = CellState::kNoData;
  bool in_zone = false;  // in the cleaned zone
};

struct ZoneMap {
  BinAxis x;                               // first axis (dp for dp,q; x for x,dp), SI
  BinAxis y;                               // second axis
  std::vector<ZoneCell> cells;             // row-major: cells[iy * nx + ix]
  std::vector<ZonePolygon> polygons;       // zone boundary parts, largest first; empty = empty zone
  std::optional<ZoneRectangle> rectangle;  // largest axis-aligned rectangle inside the zone
  std::size_t samples = 0;                 // samples binned

  bool empty() const { return polygons.empty(); }
  const ZoneCell& cell(int ix, int iy) const { return cells[static_cast<std::size_t>(iy) * x.cells() + ix]; }
  // True when (a, b) (SI, the map's axes) falls in a cell of the cleaned zone.
  bool Contains(double a, double b) const;
  // The lowest statistic over cells with data, the best the data got (nullopt: no cell has data).
  std::optional<double> BestStatistic(ZoneStatistic statistic) const;
};

// Builds the map from samples (a[i], b[i]) with %RSRE rsre[i] (same lengths, >= 1 sample, all
// finite; programmer error otherwise). Bins from ChooseBinAxis over the samples' range with
// options.grid_x x options.grid_y cells. options must be valid (Validate()).
ZoneMap BuildZoneMap(std::span<const double> a, std::span<const double> b, std::span<const double> rsre,
                     const ZoneOptions& options);

}  // namespace valvemap

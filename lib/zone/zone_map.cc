#include "zone/zone_map.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace valvemap {
namespace {

// Percentile of the per-cell distribution the p95 statistic reports.
constexpr double kPercentile = 0.95;

double Statistic(const ZoneCell& cell, ZoneStatistic statistic) {
  return statistic == ZoneStatistic::kMean ? cell.mean_percent : cell.p95_percent;
}

}  // namespace

std::string ToString(CellState state) {
  switch (state) {
    case CellState::kNoData:
      return "no-data";
    case CellState::kGood:
      return "good";
    case CellState::kBad:
      break;
  }
  return "bad";
}

bool ZoneMap::Contains(double a, double b) const {
  const int ix = x.Cell(a);
  const int iy = y.Cell(b);
  return ix >= 0 && iy >= 0 && cell(ix, iy).in_zone;
}

std::optional<double> ZoneMap::BestStatistic(ZoneStatistic statistic) const {
  std::optional<double> best;
  for (const ZoneCell& c : cells) {
    if (c.state == CellState::kNoData) continue;
    best = std::min(best.value_or(Statistic(c, statistic)), Statistic(c, statistic));
  }
  return best;
}

ZoneMap BuildZoneMap(std::span<const double> a, std::span<const double> b, std::span<const double> rsre,
                     const ZoneOptions& options) {
  VALVEMAP_CHECK(a.size() == b.size() && a.size() == rsre.size() && !a.empty());
  ZoneMap map;
  map.x = ChooseBinAxis(a, options.grid_x);
  map.y = ChooseBinAxis(b, options.grid_y);
  map.samples = a.size();
  const int nx = map.x.cells();
  const int ny = map.y.cells();
  const std::size_t cell_count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  map.cells.assign(cell_count, ZoneCell{});

  // Counting sort of the samples by cell, then the statistics of each cell's slice: O(n).
  std::vector<int> cell_of(a.size());
  std::vector<double> sums(cell_count, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    VALVEMAP_CHECK(std::isfinite(rsre[i]));
    const int ix = map.x.Cell(a[i]);
    const int iy = map.y.Cell(b[i]);
    VALVEMAP_CHECK(ix >= 0 && iy >= 0);  // the bins span the samples
    const int cell = iy * nx + ix;
    cell_of[i] = cell;
    ++map.cells[cell].count;
    sums[cell] += rsre[i];
  }
  std::vector<std::size_t> start(cell_count + 1, 0);
  for (std::size_t c = 0; c < cell_count; ++c) start[c + 1] = start[c] + map.cells[c].count;
  std::vector<double> sorted(a.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < a.size(); ++i) sorted[next[cell_of[i]]++] = rsre[i];

  CellMask good(cell_count, 0);
  CellMask has_data(cell_count, 0);
  for (std::size_t c = 0; c < cell_count; ++c) {
    ZoneCell& cell = map.cells[c];
    if (cell.count == 0) continue;
    cell.mean_percent = sums[c] / static_cast<double>(cell.count);
    const auto first = sorted.begin() + static_cast<std::ptrdiff_t>(start[c]);
    const auto rank = static_cast<std::ptrdiff_t>(std::ceil(kPercentile * static_cast<double>(cell.count))) - 1;
    std::nth_element(first, first + rank, first + static_cast<std::ptrdiff_t>(cell.count));
    cell.p95_percent = *(first + rank);
    if (cell.count < options.min_count) continue;
    has_data[c] = 1;
    cell.state = Statistic(cell, options.statistic) <= options.threshold_percent ? CellState::kGood : CellState::kBad;
    good[c] = cell.state == CellState::kGood;
  }

  const CellMask zone = CleanCellMask(good, has_data, nx, ny, options.min_part_cells, options.max_hole_cells);
  for (std::size_t c = 0; c < cell_count; ++c) map.cells[c].in_zone = zone[c] != 0;
  map.polygons = MaskPolygons(zone, map.x, map.y);
  map.rectangle = LargestRectangle(zone, map.x, map.y);
  return map;
}

}  // namespace valvemap

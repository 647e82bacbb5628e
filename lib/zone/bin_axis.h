// One axis of the zone grid: cell edges over the data range, linear or logarithmic.
#pragma once

#include <span>
#include <vector>

namespace valvemap {

enum class BinScale { kLinear, kLog };

// Log bins are chosen when every value is > 0 and max / min >= this (a decade or more): flows
// and pressure drops of a valve test span decades, a spool range usually does not.
inline constexpr double kLogBinRangeRatio = 10.0;

struct BinAxis {
  std::vector<double> edges;  // SI, increasing, cells + 1 values
  BinScale scale = BinScale::kLinear;

  int cells() const { return static_cast<int>(edges.size()) - 1; }
  // The cell holding `value`: edges[i] <= value < edges[i + 1] (the last edge belongs to the
  // last cell); -1 outside [edges.front(), edges.back()] or for NaN.
  int Cell(double value) const;
  // SI value at fractional cell coordinate g in [0, cells()] (0 = first edge, i = edge i),
  // interpolated linearly or geometrically inside a cell as the scale says.
  double FromGrid(double g) const;
};

// `cells` cells from min(values) to max(values) (finite values only), log or linear as above.
// Precondition: at least one finite value, cells >= 1. Equal min and max are widened by 1 %
// (a held condition still gets a cell of finite size).
BinAxis ChooseBinAxis(std::span<const double> values, int cells);

}  // namespace valvemap

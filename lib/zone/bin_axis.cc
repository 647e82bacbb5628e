#include "zone/bin_axis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/error.h"

namespace valvemap {
namespace {

// Widening of a degenerate (single-valued) range, relative.
constexpr double kDegenerateWidening = 0.01;

}  // namespace

int BinAxis::Cell(double value) const {
  if (!(value >= edges.front() && value <= edges.back())) return -1;
  const int n = cells();
  double t = 0.0;
  if (scale == BinScale::kLog) {
    t = std::log(value / edges.front()) / std::log(edges.back() / edges.front());
  } else {
    t = (value - edges.front()) / (edges.back() - edges.front());
  }
  int cell = std::clamp(static_cast<int>(t * n), 0, n - 1);
  // The closed form can land one cell off at an edge through rounding: settle on the edges.
  if (value < edges[cell])
    --cell;
  else if (cell + 1 < n && value >= edges[cell + 1])
    ++cell;
  return cell;
}

double BinAxis::FromGrid(double g) const {
  const int n = cells();
  const double clamped = std::clamp(g, 0.0, static_cast<double>(n));
  const int cell = std::min(static_cast<int>(clamped), n - 1);
  const double fraction = clamped - cell;
  const double lo = edges[cell];
  const double hi = edges[cell + 1];
  return scale == BinScale::kLog ? lo * std::pow(hi / lo, fraction) : lo + fraction * (hi - lo);
}

BinAxis ChooseBinAxis(std::span<const double> values, int cells) {
  VALVEMAP_CHECK(cells >= 1);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  VALVEMAP_CHECK(lo <= hi);
  if (lo == hi) {
    const double half = lo == 0.0 ? kDegenerateWidening : std::abs(lo) * kDegenerateWidening / 2;
    lo -= half;
    hi += half;
  }
  BinAxis axis;
  axis.scale = lo > 0.0 && hi / lo >= kLogBinRangeRatio ? BinScale::kLog : BinScale::kLinear;
  axis.edges.resize(static_cast<std::size_t>(cells) + 1);
  for (int i = 0; i <= cells; ++i) {
    const double t = static_cast<double>(i) / cells;
    axis.edges[i] = axis.scale == BinScale::kLog ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
  }
  // The outer edges exactly the data range, so the extreme samples fall inside.
  axis.edges.front() = lo;
  axis.edges.back() = hi;
  return axis;
}

}  // namespace valvemap

// Grouping operating points by spool position: the "per spool position" of the thesis's
// curve-fit route (eqs 3.5-3.7) and of the per-position %RSRE.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace valvemap {

struct SpoolGroups {
  std::vector<std::size_t> id;    // per point, index into center_m
  std::vector<double> center_m;   // mean x of each group, ascending
  std::vector<std::size_t> size;  // points per group
};

// x is binned at tolerance/2; runs of occupied bins are one group, so a gap wider than
// `tolerance_m` always separates groups and one narrower than tolerance/2 never does. O(n)
// (a histogram with bins of tolerance/2, coarsened if the x range needs more than 2^22 bins).
// Precondition: tolerance_m > 0, finite x.
SpoolGroups GroupSpoolPositions(std::span<const double> x_m, double tolerance_m);

}  // namespace valvemap

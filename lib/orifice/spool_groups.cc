#include "orifice/spool_groups.h"

#include <algorithm>
#include <cmath>

#include "base/error.h"

namespace valvemap {

SpoolGroups GroupSpoolPositions(std::span<const double> x_m, double tolerance_m) {
  VALVEMAP_CHECK(tolerance_m > 0.0);
  SpoolGroups groups;
  if (x_m.empty()) return groups;
  const auto [lo, hi] = std::minmax_element(x_m.begin(), x_m.end());
  constexpr double kMaxBins = 4194304.0;  // 2^22: 32 MB of bin labels at most
  const double width = std::max(tolerance_m / 2.0, (*hi - *lo) / kMaxBins);
  const std::size_t bins = static_cast<std::size_t>((*hi - *lo) / width) + 1;
  auto bin_of = [&](double x) { return std::min(bins - 1, static_cast<std::size_t>((x - *lo) / width)); };
  std::vector<std::size_t> label(bins, 0);  // 0 = empty, else group + 1
  for (double x : x_m) label[bin_of(x)] = 1;
  std::size_t next = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    if (label[b] == 0) continue;
    if (b == 0 || label[b - 1] == 0) ++next;  // an empty bin (a gap >= tolerance/2) splits
    label[b] = next;
  }
  groups.center_m.assign(next, 0.0);
  groups.size.assign(next, 0);
  groups.id.resize(x_m.size());
  for (std::size_t i = 0; i < x_m.size(); ++i) {
    const std::size_t g = label[bin_of(x_m[i])] - 1;
    groups.id[i] = g;
    groups.center_m[g] += x_m[i];
    ++groups.size[g];
  }
  for (std::size_t g = 0; g < next; ++g) {
    groups.center_m[g] /= static_cast<double>(groups.size[g]);
  }
  return groups;
}

}  // namespace valvemap

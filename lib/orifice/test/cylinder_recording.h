// Recordings of a cylinder driven through a valve whose flow is known, read by a cylinder LVDT
// (tests/support/sampled_lvdt.h), as CSV text the reader parses: the flow from displacement is
// tested from the same files a rig writes.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "log/csv_writer.h"
#include "sampled_lvdt.h"

namespace valvemap::testing {

// 1.77 in^2 (a 1.5 in bore) = 1.14193 e-3 m^2 exactly from 1 in = 25.4 mm.
inline constexpr double kPistonArea_in2 = 1.77;
inline constexpr double kPistonArea_m2 = 1.77 * 0.0254 * 0.0254;

// Columns t [s], x [mm] (spool), dp [MPa], q [L/min] (a meter reading 0: below its resolution,
// so a fit that used it would fail), cyl [mm] (the LVDT reading of `position_m(t)`); spool
// and dp follow `spool_m(t)` and `dp_Pa(t)`. Metadata lines as given.
inline std::string CylinderRecording(const SampledLvdt& lvdt, double duration_s,
                                     const std::function<double(double)>& position_m,
                                     const std::function<double(double)>& spool_m,
                                     const std::function<double(double)>& dp_Pa,
                                     const std::vector<std::pair<std::string, std::string>>& metadata) {
  OutputColumn t{"t", "s", {}}, cyl{"cyl", "mm", {}};
  lvdt.Sample(position_m, duration_s, &t.values, &cyl.values);
  OutputColumn x{"x", "mm", {}}, dp{"dp", "MPa", {}}, q{"q", "L/min", {}};
  for (const double time : t.values) {
    x.values.push_back(spool_m(time));
    dp.values.push_back(dp_Pa(time));
    q.values.push_back(0.0);
  }
  return FormatRecording(metadata, {t, x, dp, q, cyl});
}

}  // namespace valvemap::testing

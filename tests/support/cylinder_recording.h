// Recordings of a cylinder driven through a valve whose flow is known, read by a cylinder LVDT
// (tests/support/sampled_lvdt.h), as CSV text the reader parses: the flow from displacement is
// tested from the same files a rig writes.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "log/csv_writer.h"
#include "orifice/modified_orifice.h"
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

// Cylinder runs whose true law is eq 3.8 with coefficients `truth`: one file (CSV text) per
// spool opening x = 0.04..0.28 mm by 0.04 mm; in each, four dP holds (1.5, 3, 4.5, 6 MPa) of 6 s,
// the spool closed 1 s before each (the cylinder at rest), the cylinder moving at Q(x, dP) / A
// while open; a 10 um-noise, 5 um-step LVDT at 100 Hz (seed = file number); the area 1.77 in^2
// in the metadata ("# piston area: 1.77 in^2").
inline std::vector<std::string> Eq38CylinderRuns(const std::array<double, 6>& truth) {
  const std::vector<double> dp_holds = {1.5e6, 3e6, 4.5e6, 6e6};
  constexpr double kClosed_s = 1.0, kOpen_s = 6.0, kCycle_s = kClosed_s + kOpen_s;
  std::vector<std::string> runs;
  for (int i = 1; i <= 7; ++i) {
    const double x = 4e-5 * i;
    const auto hold = [&](double t) {
      return std::min(static_cast<std::size_t>(t / kCycle_s), dp_holds.size() - 1);
    };
    const auto spool = [&](double t) { return std::fmod(t, kCycle_s) >= kClosed_s ? x : 0.0; };
    const auto dp = [&](double t) { return dp_holds[hold(t)]; };
    // Position: the integral of Q / A over the open intervals so far.
    const auto position = [&](double t) {
      double y = 0.01;
      for (std::size_t k = 0; k < dp_holds.size(); ++k) {
        const double start = static_cast<double>(k) * kCycle_s + kClosed_s;
        y += ModifiedOrificeFlow(truth, x, dp_holds[k]) / kPistonArea_m2 *
             std::clamp(t - start, 0.0, kOpen_s);
      }
      return y;
    };
    SampledLvdt lvdt;
    lvdt.seed = static_cast<std::uint64_t>(i);
    runs.push_back(CylinderRecording(lvdt, static_cast<double>(dp_holds.size()) * kCycle_s - 0.01,
                                     position, spool, dp, {{"piston area", "1.77 in^2"}}));
  }
  return runs;
}

}  // namespace valvemap::testing

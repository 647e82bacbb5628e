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

// A pressure column of a cylinder recording: its name (written in MPa) and its trace [Pa].
struct PressureTrace {
  std::string name;
  std::function<double(double)> pressure_Pa;
};

// Columns t [s], x [mm] (spool), the `pressures` [MPa], q [L/min] when `zero_meter` (a meter
// reading 0: below its resolution, so a fit that used it would fail), cyl [mm] (the LVDT
// reading of `position_m(t)`); spool and pressures follow `spool_m(t)` and the traces. Metadata
// lines as given.
inline std::string CylinderRecording(const SampledLvdt& lvdt, double duration_s,
                                     const std::function<double(double)>& position_m,
                                     const std::function<double(double)>& spool_m,
                                     const std::vector<PressureTrace>& pressures, bool zero_meter,
                                     const std::vector<std::pair<std::string, std::string>>& metadata) {
  OutputColumn t{"t", "s", {}}, cyl{"cyl", "mm", {}};
  lvdt.Sample(position_m, duration_s, &t.values, &cyl.values);
  std::vector<OutputColumn> columns = {t, {"x", "mm", {}}};
  for (const PressureTrace& p : pressures) columns.push_back({p.name, "MPa", {}});
  if (zero_meter) columns.push_back({"q", "L/min", {}});
  for (const double time : t.values) {
    columns[1].values.push_back(spool_m(time));
    for (std::size_t k = 0; k < pressures.size(); ++k) {
      columns[2 + k].values.push_back(pressures[k].pressure_Pa(time));
    }
    if (zero_meter) columns.back().values.push_back(0.0);
  }
  columns.push_back(cyl);
  return FormatRecording(metadata, columns);
}

// The meter-in recording with a dp column and a meter reading 0: t, x, dp, q, cyl.
inline std::string CylinderRecording(const SampledLvdt& lvdt, double duration_s,
                                     const std::function<double(double)>& position_m,
                                     const std::function<double(double)>& spool_m,
                                     const std::function<double(double)>& dp_Pa,
                                     const std::vector<std::pair<std::string, std::string>>& metadata) {
  return CylinderRecording(lvdt, duration_s, position_m, spool_m, {{"dp", dp_Pa}}, true, metadata);
}

// What a set of eq 3.8 cylinder runs meters, and so how the files are written.
enum class Eq38Edge {
  kDpColumn,  // meter-in on a dp column beside a meter reading 0 (t, x, dp, q, cyl)
  kPA,        // P->A, the blank side filling: x > 0, the cylinder extending; dP = ps - p1
  kAT,        // A->T, the blank side emptying: x < 0, the cylinder retracting; dP = p1 - pt
};
// kPA and kAT have no flow column: t, x, ps, p1, pt, cyl; pt 0.1 MPa, p1 1 MPa (PA) or
// pt + dP (AT), ps p1 + dP (PA) or 10 MPa (AT). Their metadata also gives a rod area (1 in^2),
// which neither A-port edge may use.
inline constexpr double kEq38RodArea_m2 = 0.0254 * 0.0254;

// Cylinder runs whose true law is eq 3.8 with coefficients `truth`: one file (CSV text) per
// spool opening |x| = 0.04..0.28 mm by 0.04 mm; in each, four dP holds (1.5, 3, 4.5, 6 MPa) of
// 6 s, the spool closed 1 s before each (the cylinder at rest), the cylinder moving at
// Q(|x|, dP) / A while open (extending, or retracting for kAT); a 10 um-noise, 5 um-step LVDT at
// 100 Hz (seed = file number); the area 1.77 in^2 in the metadata ("# piston area: 1.77 in^2").
inline std::vector<std::string> Eq38CylinderRuns(const std::array<double, 6>& truth,
                                                 Eq38Edge edge = Eq38Edge::kDpColumn) {
  const std::vector<double> dp_holds = {1.5e6, 3e6, 4.5e6, 6e6};
  constexpr double kClosed_s = 1.0, kOpen_s = 6.0, kCycle_s = kClosed_s + kOpen_s;
  constexpr double kTank_Pa = 0.1e6, kMeterInPort_Pa = 1e6, kMeterOutSupply_Pa = 10e6;
  const double direction = edge == Eq38Edge::kAT ? -1.0 : 1.0;  // spool sign and stroke
  std::vector<std::string> runs;
  for (int i = 1; i <= 7; ++i) {
    const double x = 4e-5 * i;
    const auto hold = [&](double t) { return std::min(static_cast<std::size_t>(t / kCycle_s), dp_holds.size() - 1); };
    const auto spool = [&](double t) { return std::fmod(t, kCycle_s) >= kClosed_s ? direction * x : 0.0; };
    const auto dp = [&](double t) { return dp_holds[hold(t)]; };
    // Position: the integral of Q / A over the open intervals so far.
    const auto position = [&](double t) {
      double y = 0.01;
      for (std::size_t k = 0; k < dp_holds.size(); ++k) {
        const double start = static_cast<double>(k) * kCycle_s + kClosed_s;
        y += direction * ModifiedOrificeFlow(truth, x, dp_holds[k]) / kPistonArea_m2 *
             std::clamp(t - start, 0.0, kOpen_s);
      }
      return y;
    };
    SampledLvdt lvdt;
    lvdt.seed = static_cast<std::uint64_t>(i);
    const double duration_s = static_cast<double>(dp_holds.size()) * kCycle_s - 0.01;
    if (edge == Eq38Edge::kDpColumn) {
      runs.push_back(CylinderRecording(lvdt, duration_s, position, spool, dp, {{"piston area", "1.77 in^2"}}));
      continue;
    }
    const bool meter_in = edge == Eq38Edge::kPA;
    const std::vector<PressureTrace> ports = {
        {"ps", [&](double t) { return meter_in ? kMeterInPort_Pa + dp(t) : kMeterOutSupply_Pa; }},
        {"p1", [&](double t) { return meter_in ? kMeterInPort_Pa : kTank_Pa + dp(t); }},
        {"pt", [&](double) { return kTank_Pa; }}};
    runs.push_back(CylinderRecording(lvdt, duration_s, position, spool, ports, false,
                                     {{"piston area", "1.77 in^2"}, {"rod area", "1 in^2"}}));
  }
  return runs;
}

}  // namespace valvemap::testing

// The valve map from the cylinder's displacement alone (thesis Sec. 3.2.3) on the virtual rig's
// low-flow recordings (lib/sim SimulateLowFlow, default rig and options), against the
// simulator's true valve flow q_valve_true: the same fit done on q_valve_true itself is the
// yardstick (the equation's own error on this valve), and the displacement route may add at
// most half again (the Done-when figure). Also: the zone built from the displacement flow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "log/csv_reader.h"
#include "orifice/displacement_flow.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_fit.h"
#include "sim/procedures.h"
#include "zone/zone_analysis.h"

namespace valvemap {
namespace {

constexpr double kLitrePerMinute_m3_per_s = 1e-3 / 60.0;

struct LowFlowSet {
  std::vector<Recording> meter_truth;   // q = q_valve_true (the flow a perfect meter reads)
  std::vector<Recording> displacement;  // q from the cylinder LVDT; the meter column unused
  std::vector<DisplacementFlow> flows;
};

const LowFlowSet& Set() {
  static const LowFlowSet set = [] {
    LowFlowSet s;
    sim::LowFlowOptions extension;  // the arm raised: the meter-in (P->A) runs
    extension.retraction = false;
    auto runs = sim::SimulateLowFlow(sim::SimulationSetup{}, extension);
    EXPECT_TRUE(runs.has_value());
    ReadOptions truth;
    truth.column_overrides[Role::kFlow] = "q_valve_true";
    for (const sim::SimulatedRun& run : *runs) {
      const std::string text = FormatRecording(run.metadata, run.columns);
      std::vector<std::string> warnings;
      s.meter_truth.push_back(*ParseRecording(text, run.name + ".csv", truth, &warnings));
      s.displacement.push_back(*ParseRecording(text, run.name + ".csv", ReadOptions{}, &warnings));
    }
    std::vector<std::string> warnings;
    auto flows = UseDisplacementFlow(&s.displacement, {}, &warnings);
    EXPECT_TRUE(flows.has_value()) << flows.error().message;
    s.flows = *flows;
    return s;
  }();
  return set;
}

FlowPoints Points(const std::vector<Recording>& recordings) {
  FlowPoints points;
  std::vector<std::string> warnings;
  for (const Recording& r : recordings) {
    auto source = AppendFlowPoints(r, FlowPointOptions{}, &points, &warnings);
    EXPECT_TRUE(source.has_value()) << source.error().message;
  }
  return points;
}

// Mean %RSRE (eq 3.15) of `model` against the true flow at the recorded operating points
// (steady-window means of x, dP and q_valve_true), and the same over 0.4-1.2 mm.
struct Score {
  double mean_pct = 0.0, low_mean_pct = 0.0;
  std::size_t points = 0, low_points = 0;
};
Score Against(const ModifiedOrifice& model, const FlowPoints& truth) {
  Score s;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double e = RootSquaredRelativeError_pct(truth.q_m3_per_s[i],
                                                  model.Flow(truth.x_m[i], truth.dp_Pa[i]));
    s.mean_pct += e;
    ++s.points;
    if (truth.x_m[i] >= 0.39e-3 && truth.x_m[i] <= 1.21e-3) {
      s.low_mean_pct += e;
      ++s.low_points;
    }
  }
  s.mean_pct /= static_cast<double>(s.points);
  s.low_mean_pct /= static_cast<double>(std::max<std::size_t>(1, s.low_points));
  return s;
}

TEST(DisplacementFlowSim, MeterInMapWithinHalfAgainOfTheFitOnTheTrueFlow) {
  const LowFlowSet& set = Set();
  const FlowPoints truth = Points(set.meter_truth);
  const FlowPoints displaced = Points(set.displacement);
  auto on_truth = FitModifiedOrifice(truth, OrificeFitOptions{});
  auto on_displacement = FitModifiedOrifice(displaced, OrificeFitOptions{});
  ASSERT_TRUE(on_truth.has_value() && on_displacement.has_value());
  const Score yardstick = Against(on_truth->model, truth);
  const Score route = Against(on_displacement->model, truth);
  std::printf("points: true flow %zu, displacement %zu\n", truth.size(), displaced.size());
  std::printf("fit on q_valve_true: %s, mean %%RSRE %.3f %% (%zu points), 0.4-1.2 mm %.3f %% (%zu)\n",
              ToString(on_truth->status).c_str(), yardstick.mean_pct, yardstick.points,
              yardstick.low_mean_pct, yardstick.low_points);
  std::printf("fit on displacement: %s, mean %%RSRE %.3f %%, 0.4-1.2 mm %.3f %%\n",
              ToString(on_displacement->status).c_str(), route.mean_pct, route.low_mean_pct);
  std::printf("ratio %.3f (0.4-1.2 mm %.3f)\n", route.mean_pct / yardstick.mean_pct,
              route.low_mean_pct / yardstick.low_mean_pct);
  constexpr double kRouteFactor = 1.5;  // the Done-when figure
  EXPECT_LE(route.mean_pct, kRouteFactor * yardstick.mean_pct);
  EXPECT_GT(yardstick.low_points, 0u);
}

// The flows [L/min] the zone of `recordings`, under the map fitted to them, admits at some dP:
// the lowest and highest 0.05 L/min steps inside a zone cell; and above 1.7 L/min (the default
// arm's 0.1 rad/s, README "closed loop") the best cell's mean %RSRE.
struct Coverage {
  double lo_L_per_min = 0.0, hi_L_per_min = 0.0;
  double best_above_1_7_pct = 0.0;
};
Coverage ZoneCoverage(const std::vector<Recording>& recordings) {
  auto fit = FitModifiedOrifice(Points(recordings), OrificeFitOptions{});
  EXPECT_TRUE(fit.has_value());
  std::vector<ZoneRun> runs;
  for (const Recording& r : recordings) {
    auto run = MakeZoneRun(r, fit->model);
    if (run) runs.push_back(std::move(*run));
  }
  // The shortest runs (the arm at the top of its range within 2 s) hold no steady window and
  // count as time-varying; their line delay (0.01 s on the default rig) is searched up to 0.1 s.
  ZoneOptions options;
  options.max_delay_s = 0.1;
  auto analysis = AnalyseZone(runs, options);
  EXPECT_TRUE(analysis.has_value()) << analysis.error().message;
  const ZoneMap& map = analysis->map;
  Coverage c;
  c.best_above_1_7_pct = kMaxSampleRsrePercent;
  for (int iy = 0; iy < map.y.cells(); ++iy) {
    if (map.y.edges[static_cast<std::size_t>(iy)] < 1.7 * kLitrePerMinute_m3_per_s) continue;
    for (int ix = 0; ix < map.x.cells(); ++ix) {
      const ZoneCell& cell = map.cell(ix, iy);
      if (cell.state != CellState::kNoData) c.best_above_1_7_pct = std::min(c.best_above_1_7_pct, cell.mean_percent);
    }
  }
  bool in = false;
  for (int step = 1; step <= 200; ++step) {
    const double q = 0.05 * step;
    bool any = false;
    for (int k = 1; k <= 140; ++k) any = any || map.Contains(0.05e6 * k, q * kLitrePerMinute_m3_per_s);
    if (any && !in) c.lo_L_per_min = q;
    if (any) c.hi_L_per_min = q;
    in = in || any;
  }
  return c;
}

// Measured: the zone does not reach 1.7-6 L/min from either flow, because the map is fitted to
// steady windows and the low-flow runs at 1.6-2.6 mm reach the top of the arm's range in 1-5 s,
// before any window (2 s of held x and dP) forms: the map has no point there and its
// extrapolation reads the cells above 1.7 L/min at the 100 % cap. What the displacement route
// must not do is lose zone the true flow has: its zone reaches at least as high.
TEST(DisplacementFlowSim, ZoneFromTheDisplacementFlowReachesAsFarAsFromTheTrueFlow) {
  const LowFlowSet& set = Set();
  const Coverage truth = ZoneCoverage(set.meter_truth);
  const Coverage route = ZoneCoverage(set.displacement);
  std::printf("zone flows: from q_valve_true %.2f-%.2f L/min, from displacement %.2f-%.2f L/min; "
              "best cell above 1.7 L/min %.1f %% / %.1f %%\n",
              truth.lo_L_per_min, truth.hi_L_per_min, route.lo_L_per_min, route.hi_L_per_min,
              truth.best_above_1_7_pct, route.best_above_1_7_pct);
  EXPECT_LE(route.lo_L_per_min, truth.lo_L_per_min);
  EXPECT_GE(route.hi_L_per_min, truth.hi_L_per_min);
}

}  // namespace
}  // namespace valvemap

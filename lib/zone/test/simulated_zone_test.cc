// The zone acceptance, on the virtual rig (lib/sim): the zone computed from static-flow
// recordings agrees with the true zone (the recorded operating points where the fitted map is
// within 10 % of the noise-free flow) with IoU >= 0.8, the per-test rectangles match, and the
// dynamic check recovers the simulated line delay.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "log/csv_reader.h"
#include "log/csv_writer.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_fit.h"
#include "signal/delay_estimate.h"
#include "sim/procedures.h"
#include "tolerance.h"
#include "zone/zone_analysis.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;
using valvemap::testing::IsNearRelative;

constexpr double kMinIou = 0.8;  // the zone acceptance

// A simulated run through the real path: CSV text, then ingestion.
Recording Ingest(const sim::SimulatedRun& run) {
  std::vector<std::string> warnings;
  const std::string text = FormatRecording(run.metadata, run.columns);
  Expected<Recording> recording = ParseRecording(text, run.name + ".csv", ReadOptions{}, &warnings);
  EXPECT_TRUE(recording) << recording.error().message;
  return *recording;
}

struct Simulated {
  std::vector<sim::SimulatedRun> runs;
  std::vector<Recording> recordings;
  ModifiedOrifice model;
};

// Static-flow tests (Sec. 3.2.1) at the procedure's defaults, and the map fitted to them.
const Simulated& StaticFlow() {
  static const Simulated simulated = [] {
    Simulated s;
    sim::StaticFlowOptions options;
    auto runs = sim::SimulateStaticFlow(sim::SimulationSetup{}, options);
    EXPECT_TRUE(runs);
    s.runs = *runs;
    FlowPoints points;
    std::vector<std::string> warnings;
    for (const sim::SimulatedRun& run : s.runs) {
      s.recordings.push_back(Ingest(run));
      // The positive branch: the spool starts at 0 and the LVDT noise reads x < 0 for a few
      // samples. Runs whose flow is below the meter's floor add nothing (AppendFlowPoints says
      // so); the fit uses the others, as `valvemap fit` would be given them.
      FlowPointOptions flow_points;
      flow_points.branch = OrificeBranch::kPositive;
      static_cast<void>(AppendFlowPoints(s.recordings.back(), flow_points, &points, &warnings));
    }
    auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
    EXPECT_TRUE(fit) << fit.error().message;
    s.model = fit->model;
    return s;
  }();
  return simulated;
}

// Nearest-rank percentile of a copy of `values` (the truth side of the rectangle check).
double NearestRank(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  return values[rank - 1];
}

// The rectangle's corners are percentiles of measured samples, the truth's of the same samples'
// noise-free values: they differ by about 2.3 sigma of the sensor noise at the 1 % / 99 %
// percentiles. dp = ps - p1 from two transducers (7 kPa noise, 10 kPa mains each): sigma about
// 14 kPa, 32 kPa on dp >= 1.1 MPa is 3 %; q: 0.5 % noise plus the 0.83e-6 m^3/s quantum on
// q >= 0.8e-4 m^3/s, about 2 %. 5 % leaves margin for the meter's 50 ms lag.
constexpr double kRectangleTolerance = 0.05;

TEST(SimulatedZoneTest, ZoneAndRunRectanglesMatchTheTruth) {
  const Simulated& s = StaticFlow();
  std::vector<ZoneRun> runs;
  for (const Recording& recording : s.recordings) {
    auto run = MakeZoneRun(recording, s.model);
    ASSERT_TRUE(run) << run.error().message;
    EXPECT_FALSE(run->dynamic) << run->source;
    runs.push_back(*run);
  }
  const ZoneOptions options;
  const auto analysis = AnalyseZone(runs, options);
  ASSERT_TRUE(analysis) << analysis.error().message;
  ASSERT_FALSE(analysis->map.empty());
  ASSERT_EQ(analysis->runs.size(), runs.size());

  std::size_t both = 0, either = 0, passes = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ZoneRun& run = runs[r];
    const auto& x_true = s.runs[r].Values("x_true");
    const auto& dp_true = s.runs[r].Values("dp_true");
    const auto& q_true = s.runs[r].Values("q_true");
    double truth_sum = 0.0;
    std::vector<double> truth_dp, truth_q;
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (!run.usable[i]) continue;
      // The true zone: where the fitted map is within the threshold of the noise-free flow at
      // the true operating point.
      const double truth_rsre = RootSquaredRelativeError_pct(q_true[i], s.model.Flow(std::abs(x_true[i]), dp_true[i]));
      const bool truth = truth_rsre <= options.threshold_percent;
      const bool computed = analysis->map.Contains(run.dp_Pa[i], run.q_measured_m3_per_s[i]);
      both += truth && computed;
      either += truth || computed;
      truth_sum += std::min(truth_rsre, kMaxSampleRsrePercent);
      truth_dp.push_back(dp_true[i]);
      truth_q.push_back(q_true[i]);
    }
    const RunCheck& check = analysis->runs[r];
    const bool truth_pass = truth_sum / static_cast<double>(truth_dp.size()) <= options.threshold_percent;
    EXPECT_EQ(check.pass, truth_pass) << check.source;
    passes += check.pass;
    if (!truth_pass) continue;  // a failed run's flows include the meter's floor and spikes
    EXPECT_TRUE(IsNearRelative(check.min[0], NearestRank(truth_dp, kRunRangeLow), kRectangleTolerance,
                               check.source + " dp min [Pa]"));
    EXPECT_TRUE(IsNearRelative(check.max[0], NearestRank(truth_dp, kRunRangeHigh), kRectangleTolerance,
                               check.source + " dp max [Pa]"));
    EXPECT_TRUE(IsNearRelative(check.min[1], NearestRank(truth_q, kRunRangeLow), kRectangleTolerance,
                               check.source + " q min [m^3/s]"));
    EXPECT_TRUE(IsNearRelative(check.max[1], NearestRank(truth_q, kRunRangeHigh), kRectangleTolerance,
                               check.source + " q max [m^3/s]"));
  }
  // The map fitted to the rig is good in the middle of its range only: some runs pass, some fail.
  EXPECT_GT(passes, 0u);
  EXPECT_LT(passes, runs.size());
  const double iou = static_cast<double>(both) / static_cast<double>(either);
  EXPECT_GE(iou, kMinIou);
}

// The sinusoidal tracking test (Sec. 3.3.2) at 0.16 Hz and 4.13 MPa, checked against the zone
// of the static-flow tests. The rig delays the metered flow behind the valve's flow by the
// hose (length / wave speed) and the meter's first-order lag; there is no single delay to read
// off the parameters, so the truth is the delay between the rig's noise-free valve flow
// (q_valve_true) and the metered flow, and the check must find it, from the map's estimate
// instead of the true valve flow, within one sample period (the zone acceptance). Physically it lies
// between the hose delay and the hose delay plus the meter's time constant.
TEST(SimulatedZoneTest, DynamicCheckFindsTheLineDelay) {
  const Simulated& s = StaticFlow();
  sim::SinusoidOptions options;
  options.frequency_Hz = {0.16};
  options.supply_Pa = {4.13e6};
  auto sinusoid = sim::SimulateSinusoid(sim::SimulationSetup{}, options);
  ASSERT_TRUE(sinusoid);
  const sim::SimulatedRun& run = sinusoid->front();
  const double period = 1.0 / options.sample_rate_Hz;
  const auto truth = EstimateDelay(run.Values("q_valve_true"), run.Values("q"), period, 0.5);
  ASSERT_TRUE(truth);

  std::vector<ZoneRun> runs;
  for (const Recording& recording : s.recordings) runs.push_back(*MakeZoneRun(recording, s.model));
  auto dynamic = MakeZoneRun(Ingest(run), s.model);
  ASSERT_TRUE(dynamic) << dynamic.error().message;
  EXPECT_TRUE(dynamic->dynamic);
  runs.push_back(*dynamic);
  const auto analysis = AnalyseZone(runs, ZoneOptions{});
  ASSERT_TRUE(analysis) << analysis.error().message;
  ASSERT_EQ(analysis->dynamic.size(), 1u);
  const DynamicCheck& check = analysis->dynamic.front();
  EXPECT_TRUE(IsNearAbsolute(check.delay.delay_s, truth->delay_s, period, "delay [s]"));
  const sim::Rig rig = sim::DefaultRig();
  const double hose = rig.line.length_m / rig.line.wave_speed_m_per_s;
  EXPECT_GT(check.delay.delay_s, hose);
  EXPECT_LT(check.delay.delay_s, hose + rig.sensors.flow_time_constant_s);
  // Inside the zone the delay-corrected estimate passes, as all nine thesis cases did.
  ASSERT_GT(check.samples_in_zone, 0u);
  EXPECT_TRUE(check.pass);
}

}  // namespace
}  // namespace valvemap

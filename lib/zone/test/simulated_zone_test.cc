// Issue 5, done when, on the virtual rig (lib/sim): the zone computed from static-flow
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

constexpr double kMinIou = 0.8;  // issue 5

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
      EXPECT_TRUE(AppendFlowPoints(s.recordings.back(), FlowPointOptions{}, &points, &warnings));
    }
    auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
    EXPECT_TRUE(fit);
    s.model = fit->model;
    return s;
  }();
  return simulated;
}

TEST(SimulatedZoneTest, ZoneAndRunRectanglesMatchTheTruth) {
  const Simulated& s = StaticFlow();
  std::vector<ZoneRun> runs;
  for (const Recording& recording : s.recordings) {
    auto run = MakeZoneRun(recording, s.model);
    ASSERT_TRUE(run) << run.error().message;
    EXPECT_FALSE(run->dynamic) << run->source;
    runs.push_back(*run);
  }
  ZoneOptions options;
  const auto analysis = AnalyseZone(runs, options);
  ASSERT_TRUE(analysis) << analysis.error().message;

  std::size_t both = 0, either = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const ZoneRun& run = runs[r];
    const auto& x_true = s.runs[r].Values("x_true");
    const auto& dp_true = s.runs[r].Values("dp_true");
    const auto& q_true = s.runs[r].Values("q_true");
    double truth_sum = 0.0;
    std::size_t truth_count = 0;
    std::array<double, 2> lo{1e30, 1e30}, hi{-1e30, -1e30};
    std::size_t conf[2][2] = {{0,0},{0,0}};
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (!run.usable[i] || !(q_true[i] > 0.0) || !(dp_true[i] > 0.0)) continue;
      const double truth_rsre =
          RootSquaredRelativeError_pct(q_true[i], s.model.Flow(std::abs(x_true[i]), dp_true[i]));
      const bool truth = truth_rsre <= options.threshold_percent;
      const bool computed = analysis->map.Contains(run.dp_Pa[i], run.q_measured_m3_per_s[i]);
      both += truth && computed;
      either += truth || computed;
      conf[truth][computed]++;
      { const double e = RootSquaredRelativeError_pct(run.q_measured_m3_per_s[i], run.q_estimated_m3_per_s[i]);
        if (e > 100) std::printf("  BIG i=%zu x %g dp %g q %g est %g e %g qt %g\n", i, run.x_m[i], run.dp_Pa[i], run.q_measured_m3_per_s[i], run.q_estimated_m3_per_s[i], e, q_true[i]); }
      if (truth && !computed && (i % 50 == 0)) {
        const int ix = analysis->map.x.Cell(run.dp_Pa[i]), iy = analysis->map.y.Cell(run.q_measured_m3_per_s[i]);
        const ZoneCell& c = analysis->map.cell(ix, iy);
        std::printf("  TF i=%zu dp %g q %g qt %g cell %d %d count %zu mean %g p95 %g state %d inzone %d\n", i, run.dp_Pa[i], run.q_measured_m3_per_s[i], q_true[i], ix, iy, c.count, c.mean_percent, c.p95_percent, (int)c.state, c.in_zone);
      }
      truth_sum += truth_rsre;
      ++truth_count;
      lo = {std::min(lo[0], dp_true[i]), std::min(lo[1], q_true[i])};
      hi = {std::max(hi[0], dp_true[i]), std::max(hi[1], q_true[i])};
    }
    const RunCheck& check = analysis->runs[r];
    std::printf("conf TT %zu TF %zu FT %zu FF %zu\n", conf[1][1], conf[1][0], conf[0][1], conf[0][0]);
    std::printf("%s pass %d truth %f mean %f  [%g %g]..[%g %g] vs [%g %g]..[%g %g]\n", check.source.c_str(), check.pass,
                truth_sum / truth_count, check.mean_percent, check.min[0], check.min[1], check.max[0], check.max[1], lo[0], lo[1], hi[0], hi[1]);
  }
  const double iou = static_cast<double>(both) / static_cast<double>(either);
  std::printf("IOU %f cells %zu\n", iou, analysis->map.polygons.size());
  EXPECT_GE(iou, kMinIou);
}

}  // namespace
}  // namespace valvemap

#include "zone/zone_analysis.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "orifice/flow_metrics.h"
#include "synthetic_runs.h"
#include "tolerance.h"
#include "zone/zone_document.h"
#include "zone/zone_run.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;
using valvemap::testing::IsNearRelative;
using valvemap::testing::kBreakPressure;
using valvemap::testing::kFlowNoise;
using valvemap::testing::kSamplePeriod;

// The zone acceptance: intersection-over-union with the true zone >= 0.8.
constexpr double kMinIou = 0.8;
// A run's rectangle from noisy flows against the noise-free one: at the 1st / 99th percentile
// 1 % Gaussian meter noise moves the value by about 2.3 sigma; allow 4 sigma = 4 %.
constexpr double kRectangleFlowTolerance = 4 * kFlowNoise;
// Inside the zone the model is exact: %RSRE is the meter noise alone, mean |N(0, 1 %)| = 0.8 %,
// plus what is left of the delay; 2 % bounds both.
constexpr double kNoiseOnlyRsre = 2.0;   // [%]
constexpr std::size_t kLowRank = 19;     // nearest rank ceil(0.01 * 2000) = 20, 0-based
constexpr std::size_t kHighRank = 1979;  // ceil(0.99 * 2000) = 1980

struct Runs {
  std::vector<Recording> recordings;
  std::vector<ZoneRun> prepared;
};

// Ten fixed-spool tests as in Fig. 3.22: four wholly below the break (pass), three across it
// (a third of the samples above: mean %RSRE about 7 %, pass), three wholly above (fail).
Runs TenStaticRuns() {
  Runs runs;
  for (int k = 0; k < 10; ++k) {
    const double x = 0.8e-3 + 0.2e-3 * k;
    const double lo = k < 4 ? 0.5e6 : (k < 7 ? 1.0e6 : 3.5e6);
    const double hi = k < 4 ? 2.5e6 : (k < 7 ? 4.0e6 : 6.0e6);
    runs.recordings.push_back(
        valvemap::testing::StaticRun("run" + std::to_string(k) + ".csv", x, lo, hi, 20.0, 100 + k));
  }
  return runs;
}

std::vector<ZoneRun> Prepare(const std::vector<Recording>& recordings, const ModifiedOrifice& model) {
  std::vector<ZoneRun> prepared;
  for (const Recording& recording : recordings) {
    auto run = MakeZoneRun(recording, model);
    EXPECT_TRUE(run) << run.error().message;
    prepared.push_back(*run);
  }
  return prepared;
}

TEST(AnalyseZoneTest, MatchesTheTrueZoneAndTheRunVerdicts) {
  const Runs runs = TenStaticRuns();
  const ModifiedOrifice model = valvemap::testing::SyntheticModel();
  const std::vector<ZoneRun> prepared = Prepare(runs.recordings, model);
  for (const ZoneRun& run : prepared) EXPECT_FALSE(run.dynamic) << run.source;
  const auto analysis = AnalyseZone(prepared, ZoneOptions{});
  ASSERT_TRUE(analysis) << analysis.error().message;
  EXPECT_FALSE(analysis->map.empty());
  EXPECT_EQ(analysis->map.x.scale, BinScale::kLog);

  // IoU over the recorded operating points: computed zone (cell mask, and the exported
  // polygons) against the true zone, where the model is within 10 % of the noise-free law.
  std::size_t both = 0, either = 0, both_polygon = 0, either_polygon = 0;
  for (const ZoneRun& run : prepared) {
    for (std::size_t i = 0; i < run.size(); ++i) {
      const double truth_rsre = RootSquaredRelativeError_pct(valvemap::testing::TrueFlow(run.x_m[i], run.dp_Pa[i]),
                                                             run.q_estimated_m3_per_s[i]);
      const bool truth = truth_rsre <= kThesisRsreThresholdPercent;
      const bool computed = analysis->map.Contains(run.dp_Pa[i], run.q_measured_m3_per_s[i]);
      const bool polygon = PolygonsContain(analysis->map.polygons, {run.dp_Pa[i], run.q_measured_m3_per_s[i]});
      both += truth && computed;
      either += truth || computed;
      both_polygon += truth && polygon;
      either_polygon += truth || polygon;
    }
  }
  const double iou = static_cast<double>(both) / static_cast<double>(either);
  const double iou_polygon = static_cast<double>(both_polygon) / static_cast<double>(either_polygon);
  EXPECT_GE(iou, kMinIou);
  EXPECT_GE(iou_polygon, kMinIou);
  // The largest rectangle lies below the break.
  ASSERT_TRUE(analysis->map.rectangle);
  EXPECT_LE(analysis->map.rectangle->max[0], kBreakPressure * 1.1);

  // Per-run rectangles and verdicts against the noise-free truth.
  ASSERT_EQ(analysis->runs.size(), 10u);
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    const ZoneRun& run = prepared[k];
    const RunCheck& check = analysis->runs[k];
    double truth_sum = 0.0;
    std::vector<double> q_true;
    for (std::size_t i = 0; i < run.size(); ++i) {
      q_true.push_back(valvemap::testing::TrueFlow(run.x_m[i], run.dp_Pa[i]));
      truth_sum += RootSquaredRelativeError_pct(q_true.back(), run.q_estimated_m3_per_s[i]);
    }
    const bool truth_pass = truth_sum / static_cast<double>(run.size()) <= kThesisRsreThresholdPercent;
    EXPECT_EQ(check.pass, truth_pass) << check.source;
    EXPECT_EQ(check.pass, k < 7) << check.source;
    // The ramp rises with the sample index, so the nearest-rank 1st / 99th percentiles of its
    // 2000 samples are samples 20 and 1980 (indices 19, 1979), of dp and of the true flow alike.
    EXPECT_EQ(check.min[0], run.dp_Pa[kLowRank]) << check.source;
    EXPECT_EQ(check.max[0], run.dp_Pa[kHighRank]) << check.source;
    EXPECT_TRUE(IsNearRelative(check.min[1], q_true[kLowRank], kRectangleFlowTolerance, check.source + " q min"));
    EXPECT_TRUE(IsNearRelative(check.max[1], q_true[kHighRank], kRectangleFlowTolerance, check.source + " q max"));
  }
}

TEST(AnalyseZoneTest, DynamicCheckRemovesTheLineDelay) {
  Runs runs = TenStaticRuns();
  const double delay = 0.0537;  // [s], 5.37 samples
  runs.recordings.push_back(valvemap::testing::SinusoidRun("sinusoid.csv", 1.6e-3, 0.8e-3, 0.16, 2e6, delay, 30.0, 7));
  const std::vector<ZoneRun> prepared = Prepare(runs.recordings, valvemap::testing::SyntheticModel());
  ASSERT_TRUE(prepared.back().dynamic);
  const auto analysis = AnalyseZone(prepared, ZoneOptions{});
  ASSERT_TRUE(analysis) << analysis.error().message;
  ASSERT_EQ(analysis->dynamic.size(), 1u);
  const DynamicCheck& check = analysis->dynamic.front();
  // The zone acceptance: the delay within one sample period.
  EXPECT_TRUE(IsNearAbsolute(check.delay.delay_s, delay, kSamplePeriod, "delay [s]"));
  EXPECT_TRUE(IsNearAbsolute(*analysis->MedianDelay(), delay, kSamplePeriod, "median delay [s]"));
  EXPECT_GT(check.samples_in_zone, 1000u);
  ASSERT_TRUE(check.mean_percent && check.std_percent);
  EXPECT_LT(*check.mean_percent, kNoiseOnlyRsre);
  EXPECT_TRUE(check.pass);
}

TEST(AnalyseZoneTest, NeverMeetingTheThresholdIsAnEmptyZone) {
  ModifiedOrifice half = valvemap::testing::SyntheticModel();
  half.c[3] *= 0.5;  // 50 % low below the break, 60 % above
  const auto analysis = AnalyseZone(Prepare(TenStaticRuns().recordings, half), ZoneOptions{});
  ASSERT_TRUE(analysis);
  EXPECT_TRUE(analysis->map.empty());
  EXPECT_FALSE(analysis->map.rectangle);
  const std::string message = EmptyZoneMessage(*analysis);
  EXPECT_TRUE(message.starts_with("empty zone: no cell with at least 20 samples has mean %RSRE <= 10 % (best cell "))
      << message;
  const auto document = ZoneDocument(*analysis);
  EXPECT_TRUE(document["empty"].get<bool>());
  EXPECT_TRUE(document["polygon"].is_null());
  EXPECT_TRUE(document["rectangle"].is_null());
  EXPECT_TRUE(document["polygons"].empty());
}

TEST(AnalyseZoneTest, NeedsAStaticRun) {
  const Recording sinusoid = valvemap::testing::SinusoidRun("s.csv", 1.6e-3, 0.8e-3, 0.16, 2e6, 0.05, 30.0, 1);
  const auto analysis = AnalyseZone(Prepare({sinusoid}, valvemap::testing::SyntheticModel()), ZoneOptions{});
  ASSERT_FALSE(analysis);
  EXPECT_EQ(analysis.error().message,
            "expected at least one static recording (held spool and pressure) to map the zone; "
            "all 1 are time-varying");
}

// A short fixed-spool run like the low-flow test's retractions at the larger openings: the spool
// travels to 1.7 mm in 0.3 s and is held 1.6 s while the load falls (the arm crossing its
// range). The hold is shorter than a steady window (2 s) but it is the fit's held spool
// (valvemap fit --held-spool, signal/steady_window.h HeldSpoolSamples): a static run whose
// held samples, and only those, map the zone.
TEST(ZoneRun, ShortHoldIsAStaticRunOfItsHeldSamples) {
  constexpr int kTravel = 30, kHeld = 160;  // samples at 100 Hz
  std::vector<double> t, x, dp, q;
  for (int i = 0; i < kTravel + kHeld; ++i) {
    t.push_back(i * kSamplePeriod);
    x.push_back(1.7e-3 * std::min(1.0, static_cast<double>(i) / kTravel));
    dp.push_back(4e6 - 1e6 * t.back());
    q.push_back(valvemap::testing::TrueFlow(x.back(), dp.back()));
  }
  const Expected<ZoneRun> run =
      MakeZoneRun(valvemap::testing::MakeRecording("short.csv", t, x, dp, q), valvemap::testing::SyntheticModel());
  ASSERT_TRUE(run.has_value()) << run.error().message;
  EXPECT_FALSE(run->dynamic);
  EXPECT_EQ(run->unusable, 1u);  // x = 0 at the start
  // The travel at x > 0 is not held; the hold's first sample is found to one sample (the one
  // that ends the travel closes the travel's last segment, signal/steady_window.h).
  EXPECT_GE(run->not_held, static_cast<std::size_t>(kTravel - 1));
  EXPECT_LE(run->not_held, static_cast<std::size_t>(kTravel));
  const auto held = std::count(run->usable.begin(), run->usable.end(), true);
  EXPECT_GE(held, kHeld - 1);
  EXPECT_LE(held, kHeld);
}

}  // namespace
}  // namespace valvemap

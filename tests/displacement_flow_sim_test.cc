// The valve map from the cylinder's displacement alone (thesis Sec. 3.2.3) on the virtual rig's
// low-flow recordings (lib/sim SimulateLowFlow, default rig and options), against the
// simulator's true valve flow q_valve_true: the same fit done on q_valve_true itself is the
// yardstick (the equation's own error on this valve), and the displacement route may add at
// most half again (the acceptance figure).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "log/csv_reader.h"
#include "orifice/displacement_flow.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_fit.h"
#include "sim/procedures.h"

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
  constexpr double kRouteFactor = 1.5;  // the acceptance figure
  EXPECT_LE(route.mean_pct, kRouteFactor * yardstick.mean_pct);
  EXPECT_GT(yardstick.low_points, 0u);
}

// The zone's reach (1.7-6 L/min, the flows of the default arm) is the pipeline's: the bundled
// low-flow recordings at 0.05 mm steps through 1.3-1.7 mm, every sample while the spool is held
// (valvemap fit --held-spool), checked by data/regress.toml's low-flow-maps case.

}  // namespace
}  // namespace valvemap

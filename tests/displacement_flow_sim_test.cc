// The valve map from the cylinder's displacement alone (thesis Sec. 3.2.3) on the virtual rig's
// low-flow recordings (lib/sim SimulateLowFlow, default rig and options), against the
// simulator's true valve flow q_valve_true: the same fit done on q_valve_true itself is the
// yardstick (the equation's own error on this valve), and the displacement route may add at
// most half again (the acceptance figure). Both edges of port A: the meter-in map (P->A) from
// the extension runs, the meter-out map (A->T, valvemap fit --edge AT) from the retraction runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "log/csv_reader.h"
#include "orifice/displacement_flow.h"
#include "orifice/flow_metrics.h"
#include "orifice/flow_points.h"
#include "orifice/metering_edge.h"
#include "orifice/orifice_fit.h"
#include "sim/procedures.h"

namespace valvemap {
namespace {

constexpr double kLitrePerMinute_m3_per_s = 1e-3 / 60.0;

struct LowFlowSet {
  std::vector<Recording> meter_truth;   // q = q_valve_true (the flow a perfect meter reads)
  std::vector<Recording> displacement;  // q from the cylinder LVDT; the meter column unused
  std::vector<DisplacementFlow> flows;
  std::optional<MeteringEdge> edge;  // the retraction runs' A->T (valvemap fit --edge AT)
};

// The extension runs (the arm raised: meter-in, P->A, on the dp column as a fit without --edge
// takes it) or the retraction runs (the arm lowered: meter-out, A->T, as --edge AT takes it,
// with the blank side's area: port A). The valvemap fit route, in-process.
LowFlowSet MakeSet(bool retraction) {
  LowFlowSet s;
  sim::LowFlowOptions options;
  options.extension = !retraction;
  options.retraction = retraction;
  if (retraction) s.edge = MeteringEdge::kAT;
  auto runs = sim::SimulateLowFlow(sim::SimulationSetup{}, options);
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
  DisplacementFlowOptions flow_options;
  if (s.edge) flow_options.port_side = WorkPortSide(*s.edge);
  auto flows = UseDisplacementFlow(&s.displacement, flow_options, &warnings);
  EXPECT_TRUE(flows.has_value()) << flows.error().message;
  s.flows = *flows;
  if (s.edge) {
    for (std::vector<Recording>* set : {&s.meter_truth, &s.displacement}) {
      for (Recording& r : *set) EXPECT_TRUE(SelectMeteringEdge(*s.edge, &r).has_value());
    }
  }
  return s;
}

const LowFlowSet& MeterInSet() {
  static const LowFlowSet set = MakeSet(false);
  return set;
}

const LowFlowSet& MeterOutSet() {
  static const LowFlowSet set = MakeSet(true);
  return set;
}

std::optional<OrificeBranch> Branch(const LowFlowSet& set) {
  if (!set.edge) return std::nullopt;
  return OpeningBranch(*set.edge);
}

FlowPoints Points(const std::vector<Recording>& recordings, std::optional<OrificeBranch> branch) {
  FlowPoints points;
  FlowPointOptions options;
  options.branch = branch;
  std::vector<std::string> warnings;
  for (const Recording& r : recordings) {
    auto source = AppendFlowPoints(r, options, &points, &warnings);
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
    const double e = RootSquaredRelativeError_pct(truth.q_m3_per_s[i], model.Flow(truth.x_m[i], truth.dp_Pa[i]));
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

// The map by displacement alone and the yardstick fit on the true flow, both scored against the
// true flow at its recorded operating points, printed.
struct Comparison {
  Score yardstick, route;
  Termination yardstick_status = Termination::kNoConvergence, route_status = Termination::kNoConvergence;
};
void ExpectBothConverged(const Comparison& c) {
  EXPECT_EQ(c.yardstick_status, Termination::kConverged);
  EXPECT_EQ(c.route_status, Termination::kConverged);
}
Comparison Compare(const LowFlowSet& set) {
  const FlowPoints truth = Points(set.meter_truth, Branch(set));
  const FlowPoints displaced = Points(set.displacement, Branch(set));
  OrificeFitOptions options;
  options.branch = Branch(set).value_or(OrificeBranch::kPositive);
  auto on_truth = FitModifiedOrifice(truth, options);
  auto on_displacement = FitModifiedOrifice(displaced, options);
  EXPECT_TRUE(on_truth.has_value() && on_displacement.has_value());
  Comparison c;
  if (!on_truth || !on_displacement) return c;
  c.yardstick = Against(on_truth->model, truth);
  c.route = Against(on_displacement->model, truth);
  c.yardstick_status = on_truth->summary.termination;
  c.route_status = on_displacement->summary.termination;
  std::printf("%s: points: true flow %zu, displacement %zu\n", set.edge ? "A->T" : "P->A", truth.size(),
              displaced.size());
  std::printf("fit on q_valve_true: %s, mean %%RSRE %.3f %% (%zu points), 0.4-1.2 mm %.3f %% (%zu)\n",
              ToString(on_truth->summary.termination).c_str(), c.yardstick.mean_pct, c.yardstick.points,
              c.yardstick.low_mean_pct, c.yardstick.low_points);
  std::printf("fit on displacement: %s, mean %%RSRE %.3f %%, 0.4-1.2 mm %.3f %%\n",
              ToString(on_displacement->summary.termination).c_str(), c.route.mean_pct, c.route.low_mean_pct);
  std::printf("ratio %.3f (0.4-1.2 mm %.3f)\n", c.route.mean_pct / c.yardstick.mean_pct,
              c.route.low_mean_pct / c.yardstick.low_mean_pct);
  return c;
}

constexpr double kRouteFactor = 1.5;  // the acceptance figure

// Measured (deterministic: the default seed): meter-in 17.38 % against 15.68 % at 87 points,
// 1.11x; meter-out 11.12 % against 10.56 % at 69 points, 1.05x (0.4-1.2 mm: 1.54 / 1.57 % and
// 0.50 / 0.44 %).
TEST(DisplacementFlowSim, MeterInMapWithinHalfAgainOfTheFitOnTheTrueFlow) {
  const Comparison c = Compare(MeterInSet());
  ExpectBothConverged(c);
  EXPECT_LE(c.route.mean_pct, kRouteFactor * c.yardstick.mean_pct);
  EXPECT_GT(c.yardstick.low_points, 0u);
}

TEST(DisplacementFlowSim, MeterOutMapWithinHalfAgainOfTheFitOnTheTrueFlow) {
  const Comparison c = Compare(MeterOutSet());
  ExpectBothConverged(c);
  EXPECT_EQ(MeterOutSet().flows.front().side(), "blank");  // A->T empties the blank side
  EXPECT_LE(c.route.mean_pct, kRouteFactor * c.yardstick.mean_pct);
  EXPECT_GT(c.yardstick.low_points, 0u);
}

// The zone's reach (1.7-6 L/min, the flows of the default arm) is the pipeline's: the bundled
// low-flow recordings at 0.05 mm steps through 1.3-1.7 mm, every sample while the spool is held
// (valvemap fit --held-spool), checked by data/regress.toml's low-flow-maps case.

}  // namespace
}  // namespace valvemap

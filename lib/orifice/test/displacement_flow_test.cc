// The flow from displacement (thesis Sec. 3.2.3) against an analytic cylinder, and a valve map
// fitted from it on recordings whose true law is eq 3.8.
#include "orifice/displacement_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cylinder_recording.h"
#include "log/csv_reader.h"
#include "orifice/flow_points.h"
#include "orifice/flow_source.h"
#include "orifice/metering_edge.h"
#include "orifice/orifice_fit.h"
#include "orifice/thesis_coefficients.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::CylinderRecording;
using testing::IsNearRelative;
using testing::kPistonArea_m2;
using testing::SampledLvdt;

Recording Parse(const std::string& text, const std::string& name = "run.csv") {
  std::vector<std::string> warnings;
  auto recording = ParseRecording(text, name, ReadOptions{}, &warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  return *recording;
}

// A sine stroke, 40 mm amplitude at 0.1 Hz about 50 mm, 60 s, spool 1 mm, dP 3 MPa.
constexpr double kAmplitude_m = 0.04;
constexpr double kOmega_rad_per_s = 2.0 * std::numbers::pi * 0.1;
double Stroke(double t) { return 0.05 + kAmplitude_m * std::sin(kOmega_rad_per_s * t); }
double StrokeVelocity(double t) { return kAmplitude_m * kOmega_rad_per_s * std::cos(kOmega_rad_per_s * t); }

std::string SineStrokeRun(const std::vector<std::pair<std::string, std::string>>& metadata) {
  return CylinderRecording(
      SampledLvdt{}, 60.0, Stroke, [](double) { return 1e-3; }, [](double) { return 3e6; }, metadata);
}

struct FlowError {
  double rms_m3_per_s = 0.0;
  std::size_t kept = 0;
};

// RMS of the flow column against area(v) x v over the samples with a flow.
FlowError AgainstAnalytic(const Recording& r, double blank_m2, double rod_m2) {
  const auto t = r.Values(Role::kTime);
  const auto q = r.Values(Role::kFlow);
  FlowError e;
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] == 0.0) continue;
    const double v = StrokeVelocity(t[i]);
    const double truth = (v < 0.0 ? rod_m2 : blank_m2) * v;
    sum += (q[i] - truth) * (q[i] - truth);
    ++e.kept;
  }
  e.rms_m3_per_s = std::sqrt(sum / static_cast<double>(e.kept));
  return e;
}

TEST(DisplacementFlow, AnalyticCylinderWithTheAreaInSquareInches) {
  std::vector<Recording> runs = {Parse(SineStrokeRun({{"piston area", "1.77 in^2"}}))};
  std::vector<std::string> warnings;
  auto flows = UseDisplacementFlow(&runs, {}, &warnings);
  ASSERT_TRUE(flows.has_value()) << flows.error().message;
  const DisplacementFlow& flow = flows->front();
  EXPECT_TRUE(IsNearRelative(flow.areas.blank_m2, kPistonArea_m2, 1e-12, "area [m^2]"));
  EXPECT_EQ(flow.areas.blank_from, "metadata");
  EXPECT_EQ(flow.side(), "blank");  // no rod area: the blank side's throughout
  EXPECT_EQ(flow.velocity.lag_s, 0.0);
  // The flow column is the derived one; the meter is no longer q.
  EXPECT_EQ(runs.front().Find(Role::kFlow)->name, kDisplacementFlowColumn);

  const FlowError e = AgainstAnalytic(runs.front(), kPistonArea_m2, kPistonArea_m2);
  const double predicted =
      kPistonArea_m2 * std::hypot(flow.velocity.velocity_noise_m_per_s, flow.velocity.velocity_bias_m_per_s);
  // The error model (signal/velocity_window.h) predicts the RMS flow error to 25 % (the
  // 90th-percentile curvature stands for the record's RMS curvature; white noise exactly).
  constexpr double kPredictionFactor = 0.25;
  EXPECT_TRUE(IsNearRelative(e.rms_m3_per_s, predicted, kPredictionFactor, "RMS flow error"));
  // The reported flow noise is the noise term: at most the error, not below half of it.
  EXPECT_LE(flow.flow_noise_m3_per_s(), e.rms_m3_per_s);
  EXPECT_GE(flow.flow_noise_m3_per_s(), 0.5 * e.rms_m3_per_s);
  // Within 0.2 % of the peak flow (1.14e-3 m^2 x 25 mm/s = 1.72 L/min).
  EXPECT_LT(e.rms_m3_per_s, 2e-3 * kPistonArea_m2 * kAmplitude_m * kOmega_rad_per_s);

  // Kept: all but the record ends and a window each side of the 12 reversals (6 periods; each
  // turn is also still for |v| <= 3 sigma_v, a few samples): between 80 and 95 % of the record.
  EXPECT_EQ(flow.kept, e.kept);
  EXPECT_EQ(flow.kept + flow.dropped_ends + flow.dropped_events, flow.rows);
  EXPECT_EQ(flow.dropped_ends, static_cast<std::size_t>(2 * flow.velocity.half_window));
  const std::size_t per_turn = static_cast<std::size_t>(2 * flow.velocity.window_samples());
  EXPECT_GE(flow.dropped_events, 11 * per_turn);
  EXPECT_LE(flow.dropped_events, 13 * (per_turn + 20));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(warnings.front().starts_with("run.csv: flow from displacement: dropped ")) << warnings.front();
}

TEST(DisplacementFlow, RodSideAreaWhileRetractingAndTheOptionOverMetadata) {
  std::vector<Recording> runs = {Parse(SineStrokeRun({{"piston_area_m2", "0.005"}, {"rod area", "8 cm^2"}}))};
  std::vector<std::string> warnings;
  DisplacementFlowOptions options;
  options.areas.piston_area_m2 = kPistonArea_m2;  // wins over the metadata's 0.005 m^2
  auto flows = UseDisplacementFlow(&runs, options, &warnings);
  ASSERT_TRUE(flows.has_value()) << flows.error().message;
  const DisplacementFlow& flow = flows->front();
  EXPECT_EQ(flow.areas.blank_from, "--piston-area-m2");
  ASSERT_TRUE(flow.areas.rod_m2.has_value());
  EXPECT_TRUE(IsNearRelative(*flow.areas.rod_m2, 8e-4, 1e-12, "rod area [m^2]"));
  EXPECT_EQ(flow.side(), "blank and rod");
  // Half the stroke each way.
  EXPECT_TRUE(IsNearRelative(static_cast<double>(flow.rod_side), static_cast<double>(flow.blank_side), 0.02,
                             "rod/blank samples"));
  const FlowError e = AgainstAnalytic(runs.front(), kPistonArea_m2, 8e-4);
  EXPECT_LT(e.rms_m3_per_s, 2e-3 * kPistonArea_m2 * kAmplitude_m * kOmega_rad_per_s);
  const nlohmann::ordered_json source = FlowSourceJson(*flows);
  EXPECT_EQ(source["kind"], "displacement");
  EXPECT_EQ(source["side"], "blank and rod");
  EXPECT_DOUBLE_EQ(source["area_m2"].get<double>(), kPistonArea_m2);
  EXPECT_DOUBLE_EQ(source["window_s"].get<double>(), flow.velocity.window_s());
  EXPECT_EQ(source["lag_s"], 0.0);
  EXPECT_EQ(FlowSourceJson({})["kind"], "meter");
}

// With a metering edge the area is its work port's side whichever way the cylinder moves
// (orifice/metering_edge.h WorkPortSide): port A (PA, AT) the blank side, port B (PB, BT) the
// rod side, though the metadata gives both.
TEST(DisplacementFlow, AnEdgesWorkPortSetsTheAreaBothWays) {
  for (const MeteringEdge edge : {MeteringEdge::kPA, MeteringEdge::kAT, MeteringEdge::kPB, MeteringEdge::kBT}) {
    std::vector<Recording> runs = {Parse(SineStrokeRun({{"piston area", "1.77 in^2"}, {"rod area", "8 cm^2"}}))};
    std::vector<std::string> warnings;
    DisplacementFlowOptions options;
    options.port_side = WorkPortSide(edge);
    auto flows = UseDisplacementFlow(&runs, options, &warnings);
    ASSERT_TRUE(flows.has_value()) << flows.error().message;
    const DisplacementFlow& flow = flows->front();
    const bool port_a = edge == MeteringEdge::kPA || edge == MeteringEdge::kAT;
    EXPECT_EQ(flow.side(), port_a ? "blank" : "rod") << ToString(edge);
    const double area_m2 = port_a ? kPistonArea_m2 : 8e-4;
    const FlowError e = AgainstAnalytic(runs.front(), area_m2, area_m2);
    EXPECT_LT(e.rms_m3_per_s, 2e-3 * area_m2 * kAmplitude_m * kOmega_rad_per_s) << ToString(edge);
    EXPECT_DOUBLE_EQ(flow.flow_noise_m3_per_s(), area_m2 * flow.velocity.velocity_noise_m_per_s);
  }
}

// Eq 3.8 truth (the thesis's S_optimized set) in cylinder runs (cylinder_recording.h: 10 um-noise,
// 5 um-step LVDT at 100 Hz, area 1.77 in^2 in the metadata). The map fitted from the
// displacement flow alone (the meter reads 0) is within 3 % RMS relative of the true law at
// the recorded points.
// RMS relative error of the map fitted to the displacement flow of the eq 3.8 runs, against
// the true law at the points fitted: steady-window means, or every sample (--samples).
double MapErrorAgainstEq38(bool samples, std::size_t* point_count) {
  const auto& truth = thesis::kOptimizedCoefficients;
  std::vector<Recording> runs;
  int file = 0;
  for (const std::string& text : testing::Eq38CylinderRuns(truth)) {
    runs.push_back(Parse(text, std::to_string(++file) + ".csv"));
  }
  std::vector<std::string> warnings;
  auto flows = UseDisplacementFlow(&runs, {}, &warnings);
  EXPECT_TRUE(flows.has_value()) << flows.error().message;
  FlowPoints points;
  FlowPointOptions point_options;
  point_options.samples = samples;
  for (const Recording& run : runs) {
    auto source = AppendFlowPoints(run, point_options, &points, &warnings);
    EXPECT_TRUE(source.has_value()) << source.error().message;
  }
  *point_count = points.size();
  auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
  EXPECT_TRUE(fit.has_value()) << fit.error().message;
  double sum = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double q_true = ModifiedOrificeFlow(truth, points.x_m[i], points.dp_Pa[i]);
    const double r = fit->model.Flow(points.x_m[i], points.dp_Pa[i]) / q_true - 1.0;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(points.size()));
}

constexpr double kMapTolerance = 0.03;  // the Done-when figure: 3 % RMS relative

TEST(DisplacementFlow, MapFromDisplacementMatchesEq38) {
  std::size_t points = 0;
  EXPECT_LT(MapErrorAgainstEq38(false, &points), kMapTolerance);
  EXPECT_EQ(points, 28u);  // one steady window per hold
}

TEST(DisplacementFlow, MapFromDisplacementMatchesEq38EverySample) {
  std::size_t points = 0;
  EXPECT_LT(MapErrorAgainstEq38(true, &points), kMapTolerance);
  EXPECT_GT(points, 28u * 300u);  // most of each 6 s hold at 100 Hz
}

}  // namespace
}  // namespace valvemap

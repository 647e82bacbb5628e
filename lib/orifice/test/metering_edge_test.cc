// valvemap fit --edge (orifice/metering_edge.h): each edge's pressure drop from the port
// pressures, the spool side that opens it and the sign of its flow, on a synthetic recording
// whose numbers are exact in binary-friendly decimals (MPa, mm, L/min); the deadzone estimate
// (orifice/edge_deadzone.h) on an exact orifice law; exact texts for the errors.
#include "orifice/metering_edge.h"

#include <gtest/gtest.h>

#include <cmath>

#include "log/csv_reader.h"
#include "orifice/edge_deadzone.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_model_file.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kMPa = 1e6;
constexpr double kMm = 1e-3;
constexpr double kLitresPerMinute = 1.0 / 60000.0;  // m^3/s
// Every value below is a difference of two decimals read from text: exact to rounding.
constexpr double kRounding = 1e-12;

Recording Parse(const std::string& text) {
  std::vector<std::string> warnings;
  auto recording = ParseRecording(text, "run.csv", ReadOptions{}, &warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  return *recording;
}

// Two rows at x = +1.5 mm (P->A and B->T open) and two at x = -2 mm (A->T and P->B open); the
// meter at port A is signed: positive into the cylinder, negative out of it.
const char* kPorts =
    "x [mm],ps [MPa],p1 [MPa],p2 [MPa],pt [MPa],dp [MPa],q [L/min]\n"
    "1.5,6,4.5,1.25,0.25,9,12\n"
    "1.5,6,4,1.5,0.25,9,13\n"
    "-2,6,3.5,5,0.25,9,-8\n"
    "-2,6,3,5.5,0.25,9,-9\n";

FlowPoints EdgePoints(MeteringEdge edge, std::vector<std::string>* warnings, bool* negated) {
  Recording r = Parse(kPorts);
  Expected<EdgeFlowSign> selected = SelectMeteringEdge(edge, &r);
  EXPECT_TRUE(selected.has_value()) << selected.error().message;
  EXPECT_EQ(selected->against_edge, 0u);
  *negated = selected->negated;
  FlowPointOptions options;
  options.samples = true;
  options.branch = OpeningBranch(edge);
  FlowPoints points;
  const auto source = AppendFlowPoints(r, options, &points, warnings);
  EXPECT_TRUE(source.has_value()) << source.error().message;
  return points;
}

struct EdgeCase {
  MeteringEdge edge;
  std::vector<double> x_mm, dp_MPa, q_L_per_min;
  bool negated;
};

TEST(MeteringEdge, PressureDropSideAndFlowOfEachEdge) {
  const std::vector<EdgeCase> cases = {
      // PA: ps - p1 on the x > 0 rows, flow as read.
      {MeteringEdge::kPA, {1.5, 1.5}, {1.5, 2.0}, {12, 13}, false},
      // AT: p1 - pt on the x < 0 rows; the signed meter reads it negative: -q.
      {MeteringEdge::kAT, {2, 2}, {3.25, 2.75}, {8, 9}, true},
      // PB: ps - p2 on the x < 0 rows; the one flow column reads negative there: -q.
      {MeteringEdge::kPB, {2, 2}, {1.0, 0.5}, {8, 9}, true},
      // BT: p2 - pt on the x > 0 rows (the meter at A reads positive there: taken as read).
      {MeteringEdge::kBT, {1.5, 1.5}, {1.0, 1.25}, {12, 13}, false},
  };
  for (const EdgeCase& c : cases) {
    std::vector<std::string> warnings;
    bool negated = false;
    const FlowPoints points = EdgePoints(c.edge, &warnings, &negated);
    const std::string edge = ToString(c.edge);
    EXPECT_EQ(negated, c.negated) << edge;
    ASSERT_EQ(points.size(), 2u) << edge;
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(IsNearRelative(points.x_m[i], c.x_mm[i] * kMm, kRounding, edge + " |x| [m]"));
      EXPECT_TRUE(IsNearRelative(points.dp_Pa[i], c.dp_MPa[i] * kMPa, kRounding, edge + " dP [Pa]"));
      EXPECT_TRUE(
          IsNearRelative(points.q_m3_per_s[i], c.q_L_per_min[i] * kLitresPerMinute, kRounding, edge + " Q [m^3/s]"));
    }
    ASSERT_EQ(warnings.size(), 1u) << edge;  // the two rows of the other side
    EXPECT_EQ(warnings[0], "run.csv: 2 fitted samples on the other side of the spool (--branch " +
                               ToString(OpeningBranch(c.edge)) + ") dropped");
  }
}

TEST(MeteringEdge, NamesAndFormulas) {
  EXPECT_EQ(PressureDropFormula(MeteringEdge::kPA), "ps - p1");
  EXPECT_EQ(PressureDropFormula(MeteringEdge::kAT), "p1 - pt");
  EXPECT_EQ(PressureDropFormula(MeteringEdge::kPB), "ps - p2");
  EXPECT_EQ(PressureDropFormula(MeteringEdge::kBT), "p2 - pt");
  EXPECT_EQ(FlowPath(MeteringEdge::kAT), "A->T");
  for (const char* name : {"PA", "AT", "PB", "BT"}) EXPECT_EQ(ToString(*MeteringEdgeFromString(name)), name);
  const Expected<MeteringEdge> bad = MeteringEdgeFromString("AB");
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().message, "expected edge PA, AT, PB or BT, found \"AB\"");
}

TEST(MeteringEdge, MissingPressureIsAnExactError) {
  Recording r = Parse("x [mm],p1 [MPa],q [L/min]\n-2,3,-8\n");
  const Expected<EdgeFlowSign> at = SelectMeteringEdge(MeteringEdge::kAT, &r);
  ASSERT_FALSE(at.has_value());
  EXPECT_EQ(at.error().message,
            "run.csv: --edge AT: expected columns for roles p1 and pt (dP = p1 - pt across A->T), missing pt; "
            "headers found: x [mm], p1 [MPa], q [L/min]");
  Recording none = Parse("x [mm],q [L/min]\n2,8\n");
  const Expected<EdgeFlowSign> pb = SelectMeteringEdge(MeteringEdge::kPB, &none);
  ASSERT_FALSE(pb.has_value());
  EXPECT_EQ(pb.error().message,
            "run.csv: --edge PB: expected columns for roles ps and p2 (dP = ps - p2 across P->B), missing ps and p2; "
            "headers found: x [mm], q [L/min]");
}

// A meter spike through zero on a meter-out edge (the signed meter reads -8, -9, +6, -8 L/min
// with A->T open): the majority is negative, the edge's flow is -q, the +6 is dropped.
TEST(MeteringEdge, ReadingAgainstTheEdgeIsDropped) {
  Recording r = Parse("x [mm],p1 [MPa],pt [MPa],q [L/min]\n-2,3,0.25,-8\n-2,3,0.25,-9\n-2,3,0.25,6\n-2,3,0.25,-8\n");
  const Expected<EdgeFlowSign> sign = SelectMeteringEdge(MeteringEdge::kAT, &r);
  ASSERT_TRUE(sign.has_value());
  EXPECT_TRUE(sign->negated);
  EXPECT_EQ(sign->against_edge, 1u);
  const auto q = r.Values(Role::kFlow);
  const double expected[] = {8, 9, 0, 8};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(q[i], expected[i] * kLitresPerMinute) << "row " << i;
}

// dP <= 0 across the chosen edge is located at the high-side pressure's cell (ps is column 2).
TEST(MeteringEdge, NonPositiveDropIsLocatedAtTheHighSidePressure) {
  Recording r = Parse("x [mm],ps [MPa],p1 [MPa],q [L/min]\n1.5,6,4,12\n1.5,4,4.5,12\n");
  ASSERT_TRUE(SelectMeteringEdge(MeteringEdge::kPA, &r).has_value());
  FlowPointOptions options;
  options.samples = true;
  options.branch = OrificeBranch::kPositive;
  FlowPoints points;
  std::vector<std::string> warnings;
  ASSERT_TRUE(AppendFlowPoints(r, options, &points, &warnings).has_value());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "run.csv:3:5: 1 row with dP <= 0 Pa dropped, the first here (eq 3.8 needs dP > 0)");
}

// The deadzone estimate on an exact orifice law with an opening past x0 (eq 3.2 with a constant
// discharge coefficient): the zero crossing is x0 to rounding, its standard error zero; with a
// curved k (a Reynolds-like Cd rising with the opening) the error is what the line misses.
TEST(EdgeDeadzone, ZeroCrossingOfAnExactOrificeLaw) {
  constexpr double kX0 = 0.2e-3, kCdW = 0.61 * 1.2e-4, kRho = 870.0;
  FlowPoints points;
  // A spool passing through 0.3 mm (one sample) is not a held position.
  points.AddSample(0.3e-3, 1e6, 3 * kCdW * (0.3e-3 - kX0) * std::sqrt(2.0 * 1e6 / kRho));
  for (const double x : {0.4e-3, 0.6e-3, 0.8e-3, 1.0e-3}) {
    for (const double dp : {1e6, 2e6, 4e6, 5e6, 6e6}) {
      points.Add(x, dp, kCdW * (x - kX0) * std::sqrt(2.0 * dp / kRho), 0.0, 2);
    }
  }
  const EdgeDeadzone d = EstimateEdgeDeadzone(points, GroupSpoolPositions(points.x_m, 1e-5));
  ASSERT_TRUE(d.available) << d.note;
  constexpr double kLineExact_m = 1e-15;  // the three lowest positions lie on one line
  EXPECT_TRUE(IsNearAbsolute(d.opening_m, kX0, kLineExact_m, "x0 [m]"));
  EXPECT_TRUE(IsNearAbsolute(d.stderr_m, 0.0, kLineExact_m, "standard error [m]"));
  EXPECT_EQ(d.x_m.size(), kDeadzonePositions);

  FlowPoints two;
  two.Add(1e-3, 1e6, 1e-5, 0.0, 10);
  two.Add(2e-3, 1e6, 2e-5, 0.0, 10);
  two.Add(3e-3, 1e6, 3e-5, 0.0, 9);
  const EdgeDeadzone none = EstimateEdgeDeadzone(two, GroupSpoolPositions(two.x_m, 1e-5));
  EXPECT_FALSE(none.available);
  const std::string note = "needs at least 3 spool positions held for 10 samples or more, found 2";
  EXPECT_EQ(none.note, note);
  EXPECT_EQ(DeadzoneJson(none).dump(), "{\"available\":false,\"note\":\"" + note + "\"}");
}

// Delta-method standard error against a hand computation: k = 1, 2, 4 (x 1e-6 units) at
// x = 1, 2, 3 mm: b = 1.5e-3 per mm, a = -0.6667e-6, x0 = 0.4444 mm; residuals 1/6, -1/3, 1/6
// (x 1e-6): s^2 = 1/6 e-12, sxx = 2 mm^2; var(x0) = (var a + x0^2 var b + 2 x0 cov) / b^2.
TEST(EdgeDeadzone, StandardErrorByTheDeltaMethod) {
  FlowPoints points;
  const double k[] = {1e-6, 2e-6, 4e-6};
  for (int i = 0; i < 3; ++i) points.Add((i + 1) * 1e-3, 1e6, k[i] * 1e3, 0.0, 10);  // Q = k sqrt(1e6)
  const EdgeDeadzone d = EstimateEdgeDeadzone(points, GroupSpoolPositions(points.x_m, 1e-5));
  ASSERT_TRUE(d.available);
  const double b = 1.5e-3, a = 7.0e-6 / 3.0 - b * 2e-3, x0 = -a / b;
  const double s2 = (1.0 / 36 + 1.0 / 9 + 1.0 / 36) * 1e-12 / 1.0, sxx = 2e-6;
  const double var_b = s2 / sxx, var_a = s2 * (1.0 / 3 + 4e-6 / sxx), cov = -2e-3 * s2 / sxx;
  const double se = std::sqrt(var_a + x0 * x0 * var_b + 2 * x0 * cov) / b;
  constexpr double kArithmetic = 1e-9;
  EXPECT_TRUE(IsNearRelative(d.opening_m, x0, kArithmetic, "x0 [m]"));
  EXPECT_TRUE(IsNearRelative(d.stderr_m, se, kArithmetic, "standard error [m]"));
}

}  // namespace
}  // namespace valvemap

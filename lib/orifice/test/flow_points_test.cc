// Bad input of the fit's ingestion (issue 4 "Done when": dP <= 0 rows, Q < 0, negative x
// without --branch), with the messages pinned.
#include "orifice/flow_points.h"

#include <gtest/gtest.h>

#include "log/csv_reader.h"

namespace valvemap {
namespace {

Recording Parse(const std::string& text) {
  std::vector<std::string> warnings;
  auto recording = ParseRecording(text, "run.csv", ReadOptions{}, &warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  return *recording;
}

FlowPointOptions Samples() {
  FlowPointOptions options;
  options.samples = true;
  return options;
}

TEST(FlowPointsBadInputTest, NegativeSpoolWithoutBranch) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n-0.5,3,-10\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message,
            "run.csv: 1 rows have x < 0 (the meter-out side); choose --branch positive, negative "
            "(fit the x < 0 side on |x|) or mirrored (both sides on |x|)");
}

TEST(FlowPointsBadInputTest, NegativeFlowOnThePositiveSide) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n0.6,3,-6\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message,
            "run.csv: data row 2: expected Q >= 0 at x > 0 (meter-in), got Q = -0.0001 m^3/s");
}

TEST(FlowPointsBadInputTest, NonPositivePressureDropRowsAreDroppedWithAWarning) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n0.6,0,6\n0.7,-1,6\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(points.size(), 1u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "run.csv: 2 rows with dP <= 0 Pa dropped (eq 3.8 needs dP > 0)");
}

TEST(FlowPointsTest, NegativeBranchFitsTheMagnitudes) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n-0.5,3,-12\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  FlowPointOptions options = Samples();
  options.branch = OrificeBranch::kNegative;
  ASSERT_TRUE(AppendFlowPoints(r, options, &points, &warnings).has_value());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_DOUBLE_EQ(points.x_m[0], 0.5e-3);
  EXPECT_DOUBLE_EQ(points.q_m3_per_s[0], 12.0 / 60000.0);  // 12 L/min, sign removed
}

}  // namespace
}  // namespace valvemap

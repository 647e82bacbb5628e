// Bad input of the fit's ingestion (the map-fit acceptance: dP <= 0 rows, Q < 0, negative x
// without --branch), with the messages pinned: file:line:column of the offending cell, counted
// by hand from the texts below (lines and columns 1-based).
#include "orifice/flow_points.h"

#include <gtest/gtest.h>

#include <cstdio>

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

// A held operating condition of a static-flow run, sampled at 10 Hz.
struct Hold {
  double x_mm, dp_MPa, q_L_per_min;
  int samples;
};

// "t [s],x [mm],dp [MPa],q [L/min]" then the holds: the header is line 1, sample k line k + 2.
std::string HeldRun(const std::vector<Hold>& holds) {
  std::string text = "t [s],x [mm],dp [MPa],q [L/min]\n";
  int k = 0;
  for (const Hold& hold : holds) {
    for (int i = 0; i < hold.samples; ++i, ++k) {
      char line[96];
      std::snprintf(line, sizeof line, "%.1f,%g,%g,%g\n", 0.1 * k, hold.x_mm, hold.dp_MPa, hold.q_L_per_min);
      text += line;
    }
  }
  return text;
}

constexpr double kLitresPerMinute = 1.0 / 60000.0;  // m^3/s

TEST(FlowPointsBadInputTest, NegativeSpoolWithoutBranch) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n-0.5,3,-10\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message,
            "run.csv:3:1: expected x > 0 (meter-in) without --branch, got x = -0.5 mm (1 fitted "
            "sample on the x < 0 side); choose --branch positive, negative (fit the x < 0 side on "
            "|x|) or mirrored (both sides on |x|)");
}

TEST(FlowPointsBadInputTest, NegativeFlowOnThePositiveSide) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n0.6,3,-6\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "run.csv:3:7: expected Q > 0 at x > 0 (meter-in), got Q = -6 L/min");
}

TEST(FlowPointsBadInputTest, BothFlowSignsOnTheNegativeSide) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n-0.5,3,-10\n-0.6,3,12\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  FlowPointOptions options = Samples();
  options.branch = OrificeBranch::kNegative;
  const auto result = AppendFlowPoints(r, options, &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message,
            "run.csv:3:8: expected one flow sign on the x < 0 side (signed or magnitude), got "
            "Q = 12 L/min after Q = -10 L/min at line 2");
}

TEST(FlowPointsBadInputTest, NonPositivePressureDropRowsAreDroppedWithAWarning) {
  const Recording r = Parse("x [mm],dp [MPa],q [L/min]\n0.5,3,10\n0.6,0,6\n0.7,-1,6\n");
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, Samples(), &points, &warnings);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(points.size(), 1u);
  EXPECT_EQ(result->dropped_dp, 2u);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "run.csv:3:5: 2 rows with dP <= 0 Pa dropped, the first here (eq 3.8 needs dP > 0)");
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
  EXPECT_DOUBLE_EQ(points.q_m3_per_s[0], 12.0 * kLitresPerMinute);  // sign removed
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "run.csv: 1 fitted sample on the other side of the spool (--branch negative) dropped");
}

// A consumed recording whose rows are the points as read gives its columns to the points: the
// same points as a copy, bit for bit; one that needs a row dropped or a sign changed, or points
// already there, is copied as before.
TEST(FlowPointsTest, ConsumedRecordingGivesTheSamePointsAsACopy) {
  const std::string as_read = "x [mm],dp [MPa],q [L/min]\n0.5,3,10\n0.75,2,12\n1.25,4,30\n";
  const std::string negative = "x [mm],dp [MPa],q [L/min]\n0.5,3,10\n-0.5,3,-12\n0.75,2,12\n";
  for (const auto& [text, branch] :
       {std::pair{as_read, OrificeBranch::kPositive}, std::pair{negative, OrificeBranch::kMirrored}}) {
    FlowPointOptions options = Samples();
    options.branch = branch;
    FlowPoints copied, moved, appended;
    std::vector<std::string> warnings;
    ASSERT_TRUE(AppendFlowPoints(Parse(text), options, &moved, &warnings).has_value());
    const Recording r = Parse(text);
    ASSERT_TRUE(AppendFlowPoints(r, options, &copied, &warnings).has_value());
    ASSERT_EQ(moved.size(), 3u);
    EXPECT_EQ(moved.x_m, copied.x_m);
    EXPECT_EQ(moved.dp_Pa, copied.dp_Pa);
    EXPECT_EQ(moved.q_m3_per_s, copied.q_m3_per_s);
    EXPECT_TRUE(moved.count.empty() && moved.q_sem_m3_per_s.empty());
    // The truth of the texts: |x| in m, dP in Pa, Q positive in m^3/s.
    EXPECT_DOUBLE_EQ(moved.x_m[1], branch == OrificeBranch::kPositive ? 0.75e-3 : 0.5e-3);
    EXPECT_DOUBLE_EQ(moved.q_m3_per_s[1], 12.0 * kLitresPerMinute);
    // Into earlier points: appended after them.
    appended.AddSample(2e-3, 1e6, 1e-4);
    ASSERT_TRUE(AppendFlowPoints(Parse(text), options, &appended, &warnings).has_value());
    ASSERT_EQ(appended.size(), 4u);
    EXPECT_EQ(appended.x_m[0], 2e-3);
    EXPECT_EQ(std::vector<double>(appended.x_m.begin() + 1, appended.x_m.end()), copied.x_m);
  }
}

// Single samples store no spread and count (--samples memory); a window mean arriving later
// gives the earlier samples their standard error 0 and count 1.
TEST(FlowPointsTest, SingleSamplesCarryNoSpreadUntilAWindowMeanArrives) {
  FlowPoints points;
  points.AddSample(1e-3, 2e6, 1e-4);
  EXPECT_TRUE(points.count.empty() && points.q_sem_m3_per_s.empty());
  EXPECT_EQ(points.samples(0), 1u);
  points.Add(2e-3, 3e6, 2e-4, 1e-6, 24);
  points.AddSample(3e-3, 4e6, 3e-4);
  ASSERT_EQ(points.count.size(), 3u);
  ASSERT_EQ(points.q_sem_m3_per_s.size(), 3u);
  EXPECT_EQ(points.samples(0), 1u);
  EXPECT_EQ(points.q_sem(0), 0.0);
  EXPECT_EQ(points.samples(1), 24u);
  EXPECT_EQ(points.q_sem(1), 1e-6);
  EXPECT_EQ(points.samples(2), 1u);
  EXPECT_EQ(points.q_m3_per_s[2], 3e-4);
}

// The map-fit acceptance, item 6 as a user expects it (valvesim static-flow start-up): the spool at rest reads
// within the LVDT noise of zero (closed, dropped with a warning) and a start-up transient at
// x < 0 lies outside every steady window, so neither needs --branch; the two holds are found
// and their means are the held values.
TEST(FlowPointsTest, StartUpSamplesOutsideSteadyWindowsNeedNoBranch) {
  const Recording r = Parse(HeldRun({{0.004, 3.0, 0.0, 2},     // at rest, reads +4 um
                                     {-0.006, 3.0, 0.0, 1},    // at rest, reads -6 um
                                     {-0.05, 1.0, -0.5, 1},    // start-up transient, x < 0
                                     {0.5, 1.5, 0.0, 3},       // opening: meter still at 0
                                     {1.0, 2.0, 10.0, 30},     // held 3 s
                                     {2.0, 3.0, 20.0, 30}}));  // held 3 s
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto source = AppendFlowPoints(r, FlowPointOptions{}, &points, &warnings);
  ASSERT_TRUE(source.has_value()) << source.error().message;
  EXPECT_EQ(source->windows, 2u);
  ASSERT_EQ(points.size(), 2u);
  // Constant holds: the means are the held values to rounding (a few ulp of a 24-sample sum).
  constexpr double kMeanTolerance = 1e-12;
  EXPECT_NEAR(points.x_m[1] / 2e-3, 1.0, kMeanTolerance);
  EXPECT_NEAR(points.dp_Pa[1] / 3e6, 1.0, kMeanTolerance);
  EXPECT_NEAR(points.q_m3_per_s[0] / (10.0 * kLitresPerMinute), 1.0, kMeanTolerance);
  EXPECT_EQ(points.samples(0), 24u);  // 30 held samples less the 20 % settle part
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "run.csv: dropped 3 rows with |x| <= 0.01 mm (closed spool: LVDT noise, within the "
            "window x tolerance), 3 rows with Q = 0 (at or below the meter's resolution)");
}

// A genuinely bidirectional recording still needs --branch: the message points at the first
// averaged sample of the first x < 0 window (hold 2 starts at line 32; 6 settle samples).
TEST(FlowPointsBadInputTest, BidirectionalWindowsWithoutBranch) {
  const Recording r = Parse(HeldRun({{1.0, 2.0, 10.0, 30}, {-1.0, 2.0, -9.0, 30}}));
  FlowPoints points;
  std::vector<std::string> warnings;
  const auto result = AppendFlowPoints(r, FlowPointOptions{}, &points, &warnings);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message,
            "run.csv:38:5: expected x > 0 (meter-in) without --branch, got x = -1 mm (24 fitted "
            "samples on the x < 0 side); choose --branch positive, negative (fit the x < 0 side "
            "on |x|) or mirrored (both sides on |x|)");
}

}  // namespace
}  // namespace valvemap

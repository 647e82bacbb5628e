// --summary on a lot whose figures are known: min, median and max, the worst cases by margin to
// the limits (beyond a limit first), and the rejected cases with their failing figure.
#include "regress/fleet_summary.h"

#include <gtest/gtest.h>

#include "fleet_lot_fixture.h"

namespace valvemap::regress {
namespace {

using testing::FleetLotFixture;
using testing::RunWithFigures;

TEST(FleetSummaryTest, DistributionWorstAndRejected) {
  const FleetLotFixture lot({"c6", "c5", "c4", "c3", "c2", "c1", "c0"});
  const Manifest manifest = lot.Expanded(FleetLotFixture::TemplateText(0.0, 10.0));
  // Margins to 0 .. 10 m (as a fraction of 10 m): c0 0.5, c1 0.1, c2 0.1, c3 0.2, c4 0.2, c5 0.3,
  // c6 -0.2 (beyond the maximum).
  const std::map<std::string, double> x{{"c0", 5}, {"c1", 1}, {"c2", 9}, {"c3", 2}, {"c4", 8}, {"c5", 3}, {"c6", 12}};
  const FleetSummary summary = SummarizeFleet(RunWithFigures(manifest, x));
  EXPECT_EQ(summary.cases, 7u);
  ASSERT_EQ(summary.figures.size(), 1u);
  const FigureSummary& f = summary.figures[0];
  EXPECT_EQ(f.figure, "x");
  EXPECT_EQ(f.unit, "m");
  EXPECT_EQ(f.cases, 7u);
  EXPECT_EQ(f.min, 1.0);
  EXPECT_EQ(f.median, 5.0);
  EXPECT_EQ(f.max, 12.0);
  const std::vector<std::pair<std::string, double>> worst{{"c6", 12}, {"c1", 1}, {"c2", 9}, {"c3", 2}, {"c4", 8}};
  EXPECT_EQ(f.worst, worst);
  ASSERT_EQ(summary.rejected.size(), 1u);
  EXPECT_EQ(summary.rejected[0].name, "c6");
  EXPECT_EQ(summary.rejected[0].failing,
            std::vector<std::string>{"figure \"x\": above the acceptance limit 10 m (measured 12 m)"});
  const nlohmann::ordered_json json = FleetSummaryJson(summary);
  EXPECT_EQ(json["accepted"], 6);
  EXPECT_EQ(json["figures"][0]["worst"][0]["name"], "c6");
}

TEST(FleetSummaryTest, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  const FleetLotFixture lot({"a", "b", "c", "d"});
  const Manifest manifest = lot.Expanded(FleetLotFixture::TemplateText(0.0, 10.0));
  const FleetSummary summary = SummarizeFleet(RunWithFigures(manifest, {{"a", 1}, {"b", 2}, {"c", 4}, {"d", 9}}));
  EXPECT_EQ(summary.figures[0].median, 3.0);
  EXPECT_TRUE(summary.rejected.empty());
  EXPECT_EQ(summary.figures[0].worst.size(), 4u);
}

}  // namespace
}  // namespace valvemap::regress

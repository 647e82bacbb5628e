#include "zone/zone_map.h"

#include <gtest/gtest.h>

#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;

// Means of a few hundred exact values: rounding only.
constexpr double kStatisticTolerance = 1e-9;  // [%]

// Samples on a 2 x 2 grid over [0, 2] x [0, 2] (linear: the range is under a decade ... the
// lower-left corner is 0): cell (0, 0) gets %RSRE 1, 2, ..., 100; cell (1, 0) gets 30 samples
// of 20 %; cell (0, 1) 5 samples of 1 % (below min_count); cell (1, 1) is empty.
struct Samples {
  std::vector<double> a, b, rsre;
  void Add(double x, double y, double e) {
    a.push_back(x);
    b.push_back(y);
    rsre.push_back(e);
  }
};
Samples FourCells() {
  Samples s;
  for (int i = 1; i <= 100; ++i) s.Add(0.5, 0.5, i);
  for (int i = 0; i < 30; ++i) s.Add(1.5, 0.5, 20.0);
  for (int i = 0; i < 5; ++i) s.Add(0.5, 1.5, 1.0);
  s.Add(0.0, 0.0, 1.0);  // the range corners
  s.Add(2.0, 2.0, 1.0);  // lands in cell (1, 1): 1 sample
  return s;
}

ZoneOptions TwoByTwo() {
  ZoneOptions options;
  options.grid_x = 2;
  options.grid_y = 2;
  options.min_count = 10;
  options.min_part_cells = 1;
  return options;
}

TEST(BuildZoneMapTest, CellStatisticsAndStates) {
  const Samples s = FourCells();
  ZoneOptions options = TwoByTwo();
  options.threshold_percent = 60.0;
  const ZoneMap map = BuildZoneMap(s.a, s.b, s.rsre, options);
  EXPECT_EQ(map.x.scale, BinScale::kLinear);
  const ZoneCell& first = map.cell(0, 0);
  EXPECT_EQ(first.count, 101u);  // 1..100 plus the corner sample of 1 %
  EXPECT_TRUE(IsNearAbsolute(first.mean_percent, (5050.0 + 1.0) / 101.0, kStatisticTolerance, "mean [%]"));
  // Nearest rank ceil(0.95 * 101) = 96 of {1, 1, 2, ..., 100}: the value 95.
  EXPECT_EQ(first.p95_percent, 95.0);
  EXPECT_EQ(first.state, CellState::kGood);
  EXPECT_EQ(map.cell(1, 0).state, CellState::kGood);
  EXPECT_EQ(map.cell(0, 1).count, 5u);
  EXPECT_EQ(map.cell(0, 1).state, CellState::kNoData);  // 1 % but too few samples: never good
  EXPECT_EQ(map.cell(1, 1).state, CellState::kNoData);
  EXPECT_TRUE(map.Contains(0.2, 0.2));
  EXPECT_FALSE(map.Contains(0.2, 1.2));
  ASSERT_TRUE(map.rectangle);
  EXPECT_EQ(map.rectangle->min, (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(map.rectangle->max, (std::array<double, 2>{2.0, 1.0}));
}

TEST(BuildZoneMapTest, ThresholdAndStatisticDecide) {
  const Samples s = FourCells();
  ZoneOptions options = TwoByTwo();
  options.threshold_percent = 30.0;  // mean of cell (0, 0) is 50 %: out; cell (1, 0) 20 %: in
  ZoneMap map = BuildZoneMap(s.a, s.b, s.rsre, options);
  EXPECT_EQ(map.cell(0, 0).state, CellState::kBad);
  EXPECT_EQ(map.cell(1, 0).state, CellState::kGood);
  ASSERT_EQ(map.polygons.size(), 1u);
  options.threshold_percent = 60.0;
  options.statistic = ZoneStatistic::kP95;  // p95 95 % > 60 %: out
  map = BuildZoneMap(s.a, s.b, s.rsre, options);
  EXPECT_EQ(map.cell(0, 0).state, CellState::kBad);
  options.threshold_percent = 10.0;
  map = BuildZoneMap(s.a, s.b, s.rsre, options);
  EXPECT_TRUE(map.empty());
  EXPECT_FALSE(map.rectangle);
  EXPECT_EQ(map.BestStatistic(ZoneStatistic::kMean), 20.0);
}

}  // namespace
}  // namespace valvemap

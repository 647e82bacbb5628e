#include "zone/bin_axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearRelative;

// Edges are computed from exact inputs by pow/log: a few ulp.
constexpr double kEdgeTolerance = 1e-12;

TEST(ChooseBinAxisTest, LogWhenTheDataSpanADecade) {
  const std::vector<double> dp{0.5e6, 2e6, 5e6};  // ratio 10
  const BinAxis axis = ChooseBinAxis(dp, 2);
  EXPECT_EQ(axis.scale, BinScale::kLog);
  ASSERT_EQ(axis.edges.size(), 3u);
  EXPECT_EQ(axis.edges.front(), 0.5e6);
  EXPECT_TRUE(IsNearRelative(axis.edges[1], std::sqrt(0.5e6 * 5e6), kEdgeTolerance, "middle edge [Pa]"));
  EXPECT_EQ(axis.edges.back(), 5e6);
}

TEST(ChooseBinAxisTest, LinearBelowADecadeOrWithNonPositiveValues) {
  EXPECT_EQ(ChooseBinAxis(std::vector<double>{1e-3, 9e-3}, 4).scale, BinScale::kLinear);
  const BinAxis signed_axis = ChooseBinAxis(std::vector<double>{-1.0, 3.0, NAN}, 4);
  EXPECT_EQ(signed_axis.scale, BinScale::kLinear);
  EXPECT_EQ(signed_axis.edges, (std::vector<double>{-1.0, 0.0, 1.0, 2.0, 3.0}));
}

TEST(ChooseBinAxisTest, SingleValueGetsAFiniteCell) {
  const BinAxis axis = ChooseBinAxis(std::vector<double>{2e-3, 2e-3}, 1);
  EXPECT_TRUE(IsNearRelative(axis.edges[0], 2e-3 * 0.995, kEdgeTolerance, "low edge [m]"));
  EXPECT_TRUE(IsNearRelative(axis.edges[1], 2e-3 * 1.005, kEdgeTolerance, "high edge [m]"));
  EXPECT_EQ(axis.Cell(2e-3), 0);
}

TEST(BinAxisTest, CellsIncludeLowEdgeAndLastEdge) {
  const BinAxis axis = ChooseBinAxis(std::vector<double>{0.0, 4.0}, 4);
  EXPECT_EQ(axis.Cell(0.0), 0);
  EXPECT_EQ(axis.Cell(1.0), 1);
  EXPECT_EQ(axis.Cell(2.999), 2);
  EXPECT_EQ(axis.Cell(4.0), 3);
  EXPECT_EQ(axis.Cell(4.0001), -1);
  EXPECT_EQ(axis.Cell(-1e-9), -1);
  EXPECT_EQ(axis.Cell(NAN), -1);
}

TEST(BinAxisTest, LogCellsAtEdgesAndGridInterpolation) {
  const BinAxis axis = ChooseBinAxis(std::vector<double>{1e-5, 1e-2}, 3);  // one decade per cell
  EXPECT_EQ(axis.Cell(1e-4), 1);
  EXPECT_EQ(axis.Cell(9.99e-4), 1);
  EXPECT_EQ(axis.Cell(1e-3), 2);
  EXPECT_TRUE(IsNearRelative(axis.FromGrid(1.5), std::sqrt(1e-4 * 1e-3), kEdgeTolerance, "grid 1.5"));
  EXPECT_TRUE(IsNearRelative(axis.FromGrid(3.0), 1e-2, kEdgeTolerance, "grid 3"));
}

}  // namespace
}  // namespace valvemap

#include "zone/zone_shape.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using valvemap::testing::IsNearAbsolute;

// Traced contours are on the cell edges to half a pixel of the 16-pixel-per-cell trace.
constexpr double kVertexToleranceCells = 1.0 / 32.0 + 1e-12;

// A mask from text rows, top row first ('#' in, '.' out, 'o' out without data).
struct TextMask {
  CellMask mask;
  CellMask has_data;
  int nx = 0;
  int ny = 0;
};
TextMask FromText(const std::vector<std::string>& rows) {
  TextMask result;
  result.ny = static_cast<int>(rows.size());
  result.nx = static_cast<int>(rows.front().size());
  result.mask.assign(static_cast<std::size_t>(result.nx * result.ny), 0);
  result.has_data.assign(result.mask.size(), 1);
  for (int r = 0; r < result.ny; ++r) {
    const int iy = result.ny - 1 - r;  // text top row is the highest iy
    for (int ix = 0; ix < result.nx; ++ix) {
      const char c = rows[r][ix];
      result.mask[iy * result.nx + ix] = c == '#';
      result.has_data[iy * result.nx + ix] = c != 'o';
    }
  }
  return result;
}

// Unit cells: edges 0, 1, ..., n.
BinAxis UnitAxis(int n) {
  BinAxis axis;
  for (int i = 0; i <= n; ++i) axis.edges.push_back(i);
  return axis;
}

TEST(LargestRectangleTest, FindsTheMaximalBlock) {
  const TextMask m = FromText({
      "......",
      ".##...",
      ".####.",
      ".####.",
      "..#...",
  });
  const auto rectangle = LargestRectangle(m.mask, UnitAxis(m.nx), UnitAxis(m.ny));
  ASSERT_TRUE(rectangle);
  // Rows iy = 1, 2 (text rows 3 and 2), columns 1..4: 8 cells.
  EXPECT_EQ(rectangle->first_cell, (std::array<int, 2>{1, 1}));
  EXPECT_EQ(rectangle->last_cell, (std::array<int, 2>{4, 2}));
  EXPECT_EQ(rectangle->min, (std::array<double, 2>{1.0, 1.0}));
  EXPECT_EQ(rectangle->max, (std::array<double, 2>{5.0, 3.0}));
  EXPECT_FALSE(LargestRectangle(CellMask(30, 0), UnitAxis(6), UnitAxis(5)));
}

TEST(CleanCellMaskTest, RemovesSpecksFillsSmallHolesWithData) {
  // Top left: a speck among bad cells and the grid border (removed); bottom left: a lone good
  // cell next to cells without data and one bad cell (kept); a one-cell hole with data (filled) and one without (kept).
  const TextMask m = FromText({
      "#.......",
      "...#####",
      "ooo#.#o#",
      "o#.#####",
      "ooo.....",
  });
  const CellMask cleaned = CleanCellMask(m.mask, m.has_data, m.nx, m.ny, 2, 2);
  const TextMask expected = FromText({
      "........",
      "...#####",
      "ooo###o#",
      "o#.#####",
      "ooo.....",
  });
  EXPECT_EQ(cleaned, expected.mask);
}

TEST(MaskPolygonsTest, RectangleOfCellsHasItsCornersInSi) {
  const TextMask m = FromText({
      ".....",
      ".###.",
      ".###.",
      ".....",
  });
  BinAxis x = UnitAxis(m.nx);
  BinAxis y = UnitAxis(m.ny);
  const auto polygons = MaskPolygons(m.mask, x, y);
  ASSERT_EQ(polygons.size(), 1u);
  ASSERT_EQ(polygons[0].size(), 4u);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const auto& [a, b] : polygons[0]) {
    min_x = std::min(min_x, a);
    max_x = std::max(max_x, a);
    min_y = std::min(min_y, b);
    max_y = std::max(max_y, b);
  }
  EXPECT_TRUE(IsNearAbsolute(min_x, 1.0, kVertexToleranceCells, "left edge"));
  EXPECT_TRUE(IsNearAbsolute(max_x, 4.0, kVertexToleranceCells, "right edge"));
  EXPECT_TRUE(IsNearAbsolute(min_y, 1.0, kVertexToleranceCells, "bottom edge"));
  EXPECT_TRUE(IsNearAbsolute(max_y, 3.0, kVertexToleranceCells, "top edge"));
  EXPECT_TRUE(PolygonsContain(polygons, {2.5, 2.0}));
  EXPECT_FALSE(PolygonsContain(polygons, {4.5, 2.0}));
}

TEST(MaskPolygonsTest, PartsLargestFirstOnLogEdges) {
  const TextMask m = FromText({
      "#....",
      "..###",
      "..###",
  });
  BinAxis x = UnitAxis(m.nx);
  BinAxis y;
  y.scale = BinScale::kLog;
  y.edges = {1e-5, 1e-4, 1e-3, 1e-2};
  const auto polygons = MaskPolygons(m.mask, x, y);
  ASSERT_EQ(polygons.size(), 2u);
  EXPECT_EQ(polygons[0].size(), 4u);
  EXPECT_TRUE(PolygonsContain({polygons[0]}, {3.0, 3e-4}));
  EXPECT_TRUE(PolygonsContain({polygons[1]}, {0.5, 3e-3}));
  EXPECT_FALSE(PolygonsContain(polygons, {1.5, 3e-4}));
}

}  // namespace
}  // namespace valvemap

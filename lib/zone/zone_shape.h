// The shape of a zone on its cell grid: cleaning of the cell mask (OpenCV connected components:
// area opening and hole filling), its boundary polygons in SI (cv::findContours +
// cv::approxPolyDP) and the largest axis-aligned rectangle of cells inside it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "zone/bin_axis.h"

namespace valvemap {

// A closed polygon, vertices [first axis, second axis] in SI (e.g. [dp_Pa, q_m3_per_s]).
using ZonePolygon = std::vector<std::array<double, 2>>;

// An axis-aligned rectangle in SI, and the cells it covers (inclusive).
struct ZoneRectangle {
  std::array<double, 2> min{};
  std::array<double, 2> max{};
  std::array<int, 2> first_cell{};
  std::array<int, 2> last_cell{};
};

// Cell masks are row-major, mask[iy * nx + ix], 1 = in, 0 = out.
using CellMask = std::vector<std::uint8_t>;

// Cleans a zone mask; `has_data` marks the cells with enough samples (a cell with data that is
// not in `mask` is bad):
//  - specks: parts (8-connected) with fewer than `min_part_cells` cells whose every neighbour
//    inside the grid is bad are removed (a lone good cell inside a bad region is noise; one
//    next to cells without data, like a held operating point of a static test, is kept);
//  - holes: 4-connected regions of 0 not touching the grid border, of at most `max_hole_cells`
//    cells, all with data, are filled (a hole without data stays: no data is never good).
CellMask CleanCellMask(const CellMask& mask, const CellMask& has_data, int nx, int ny, int min_part_cells,
                       int max_hole_cells);

// Outer boundaries of the parts of `mask`, largest (in cells) first, simplified to within a
// quarter of a cell, vertices converted to SI through the axes' edges (on the cell edges to
// 1/32 of a cell). Holes inside a part are not represented (the cell mask is exact).
std::vector<ZonePolygon> MaskPolygons(const CellMask& mask, const BinAxis& x, const BinAxis& y);

// The largest rectangle (most cells; the first found in row-major order among equals) whose
// cells are all in `mask`; nullopt for an empty mask.
std::optional<ZoneRectangle> LargestRectangle(const CellMask& mask, const BinAxis& x, const BinAxis& y);

// True when `point` (SI) lies inside or on one of `polygons` (cv::pointPolygonTest).
bool PolygonsContain(const std::vector<ZonePolygon>& polygons, std::array<double, 2> point);

}  // namespace valvemap

#include "zone/zone_shape.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "base/error.h"

namespace valvemap {
namespace {

// Contours are traced on the mask magnified this many pixels per cell, so the traced boundary
// (through the centres of the boundary pixels) is within half a pixel, 1/32 cell, of the cell
// edges.
constexpr int kPixelsPerCell = 16;
// approxPolyDP tolerance [cells]: removes staircase vertices, keeps the shape.
constexpr double kSimplifyCells = 0.25;

cv::Mat ToMat(const CellMask& mask, int nx, int ny) {
  VALVEMAP_CHECK(mask.size() == static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  cv::Mat image(ny, nx, CV_8UC1);
  std::copy(mask.begin(), mask.end(), image.data);
  return image;
}

}  // namespace

CellMask CleanCellMask(const CellMask& mask, const CellMask& has_data, int nx, int ny, int min_part_cells,
                       int max_hole_cells) {
  cv::Mat image = ToMat(mask, nx, ny);
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int parts = cv::connectedComponentsWithStats(image, labels, stats, centroids, 8, CV_32S);
  const cv::Mat data = ToMat(has_data, nx, ny);
  const cv::Mat bad = (image == 0) & (data != 0);
  const cv::Mat neighbourhood = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  for (int label = 1; label < parts; ++label) {
    if (stats.at<int>(label, cv::CC_STAT_AREA) >= min_part_cells) continue;
    const cv::Mat part = labels == label;
    cv::Mat grown;
    cv::dilate(part, grown, neighbourhood, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
    const cv::Mat ring = grown & ~part;
    if (cv::countNonZero(ring & ~bad) == 0) image.setTo(0, part);
  }
  cv::Mat holes_image = image == 0;
  const int holes = cv::connectedComponentsWithStats(holes_image, labels, stats, centroids, 4, CV_32S);
  for (int label = 1; label < holes; ++label) {
    const int left = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int top = stats.at<int>(label, cv::CC_STAT_TOP);
    const int width = stats.at<int>(label, cv::CC_STAT_WIDTH);
    const int height = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    const bool touches_border = left == 0 || top == 0 || left + width == nx || top + height == ny;
    if (touches_border || stats.at<int>(label, cv::CC_STAT_AREA) > max_hole_cells) continue;
    const cv::Mat hole = labels == label;
    if (cv::countNonZero(hole & (data == 0)) > 0) continue;
    image.setTo(1, hole);
  }
  return CellMask(image.datastart, image.dataend);
}

std::vector<ZonePolygon> MaskPolygons(const CellMask& mask, const BinAxis& x, const BinAxis& y) {
  const cv::Mat cells = ToMat(mask, x.cells(), y.cells());
  cv::Mat magnified;
  cv::resize(cells, magnified, cv::Size(), kPixelsPerCell, kPixelsPerCell, cv::INTER_NEAREST);
  cv::copyMakeBorder(magnified, magnified, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(magnified, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  std::vector<std::pair<double, std::vector<cv::Point>>> sized;
  for (const auto& contour : contours) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contour, simple, kSimplifyCells * kPixelsPerCell, true);
    sized.emplace_back(cv::contourArea(contour), std::move(simple));
  }
  std::stable_sort(sized.begin(), sized.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<ZonePolygon> polygons;
  for (const auto& [area, contour] : sized) {
    ZonePolygon polygon;
    for (const cv::Point& p : contour) {
      // Pixel p (after the 1-pixel border) has its centre at grid (p - 1 + 0.5) / kPixelsPerCell.
      const double gx = (p.x - 0.5) / kPixelsPerCell;
      const double gy = (p.y - 0.5) / kPixelsPerCell;
      polygon.push_back({x.FromGrid(gx), y.FromGrid(gy)});
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

std::optional<ZoneRectangle> LargestRectangle(const CellMask& mask, const BinAxis& x, const BinAxis& y) {
  const int nx = x.cells();
  const int ny = y.cells();
  VALVEMAP_CHECK(mask.size() == static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  // Maximal rectangle by histograms: heights[ix] = run of in-cells ending at row iy; the largest
  // rectangle under each histogram with a stack (O(nx ny)).
  std::vector<int> heights(nx, 0);
  int best_area = 0;
  ZoneRectangle best;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      heights[ix] = mask[static_cast<std::size_t>(iy) * nx + ix] ? heights[ix] + 1 : 0;
    }
    std::vector<int> stack;
    for (int ix = 0; ix <= nx; ++ix) {
      const int height = ix < nx ? heights[ix] : 0;
      while (!stack.empty() && heights[stack.back()] >= height) {
        const int top = stack.back();
        stack.pop_back();
        const int left = stack.empty() ? 0 : stack.back() + 1;
        const int area = heights[top] * (ix - left);
        if (area > best_area) {
          best_area = area;
          best.first_cell = {left, iy - heights[top] + 1};
          best.last_cell = {ix - 1, iy};
        }
      }
      stack.push_back(ix);
    }
  }
  if (best_area == 0) return std::nullopt;
  best.min = {x.edges[best.first_cell[0]], y.edges[best.first_cell[1]]};
  best.max = {x.edges[best.last_cell[0] + 1], y.edges[best.last_cell[1] + 1]};
  return best;
}

bool PolygonsContain(const std::vector<ZonePolygon>& polygons, std::array<double, 2> point) {
  for (const ZonePolygon& polygon : polygons) {
    std::vector<cv::Point2f> contour;
    for (const auto& [a, b] : polygon) {
      contour.emplace_back(static_cast<float>(a), static_cast<float>(b));
    }
    const cv::Point2f query(static_cast<float>(point[0]), static_cast<float>(point[1]));
    if (cv::pointPolygonTest(contour, query, false) >= 0) return true;
  }
  return false;
}

}  // namespace valvemap

#include "plot/heat_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace valvemap::plot {
namespace {

Color PixelColor(const cv::Mat& image, PixelPoint point) {
  const cv::Vec3b bgr =
      image.at<cv::Vec3b>(static_cast<int>(std::lround(point.y)), static_cast<int>(std::lround(point.x)));
  return Color{bgr[2], bgr[1], bgr[0]};
}

// 2 x 2 cells over dp 1..3 MPa (linear) and q 1e-5..1e-3 m^3/s (log):
//   lower row: 0 %, no data; upper row: 10 %, 5 %; colour range 0..10 %.
HeatMap TwoByTwo() {
  HeatMap map;
  map.title = "test";
  map.x_axis = Axis{"dp", "MPa", 1e-6};
  map.y_axis = Axis{"q", "m^3/s", 1.0, AxisScale::kLog};
  map.color_axis = Axis{"mean %RSRE", "%"};
  map.x_edges = {1e6, 2e6, 3e6};
  map.y_edges = {1e-5, 1e-4, 1e-3};
  map.values = {0.0, NAN, 10.0, 5.0};
  map.color_min = 0.0;
  map.color_max = 10.0;
  return map;
}

TEST(HeatMapTest, CellsTakeTheirColourAndNoDataIsGrey) {
  const HeatMap map = TwoByTwo();
  const cv::Mat image = RenderHeatMap(map);
  const Frame frame = HeatMapFrame(map);
  EXPECT_EQ(PixelColor(image, frame.ToPixel(1.5e6, std::sqrt(1e-5 * 1e-4))), ViridisColor(0.0));
  EXPECT_EQ(PixelColor(image, frame.ToPixel(1.5e6, std::sqrt(1e-4 * 1e-3))), ViridisColor(1.0));
  EXPECT_EQ(PixelColor(image, frame.ToPixel(2.5e6, std::sqrt(1e-4 * 1e-3))), ViridisColor(0.5));
  const Color no_data = PixelColor(image, frame.ToPixel(2.5e6, std::sqrt(1e-5 * 1e-4)));
  EXPECT_TRUE(no_data == kNoDataFill || no_data == kNoDataHatch);
  // No colour of the map is grey: a no-data cell cannot be mistaken for a value.
  for (double f = 0.0; f <= 1.0; f += 0.01) EXPECT_NE(ViridisColor(f), kNoDataFill);
}

TEST(HeatMapTest, OverlayDrawnOverTheCells) {
  HeatMap map = TwoByTwo();
  map.overlays.push_back(
      Overlay{{{1.2e6, 2e-5}, {2.8e6, 2e-5}, {2.8e6, 8e-4}, {1.2e6, 8e-4}}, kVermillion, 3, true, "zone"});
  const cv::Mat image = RenderHeatMap(map);
  const Frame frame = HeatMapFrame(map);
  // On the left edge of the overlay, half-way up; and the middle of the top edge.
  EXPECT_EQ(PixelColor(image, frame.ToPixel(1.2e6, 1e-4)), kVermillion);
  EXPECT_EQ(PixelColor(image, frame.ToPixel(2e6, 8e-4)), kVermillion);
}

TEST(HeatMapTest, ColourBarRunsFromMinimumToMaximum) {
  const HeatMap map = TwoByTwo();
  const cv::Mat image = RenderHeatMap(map);
  const Frame frame = HeatMapFrame(map);
  // The bar sits right of the box, rows mapped linearly from 0 % (bottom edge) to 10 % (top
  // edge); the rows next to the edges (the edges themselves carry the frame) have the colours of
  // their values, the endpoints of the map to within one row.
  const double column = frame.box_right + 16 + 9;
  const double rows = frame.box_bottom - frame.box_top;
  EXPECT_EQ(PixelColor(image, {column, frame.box_bottom - 1.0}), HeatMapColor(map, 10.0 / rows));
  EXPECT_EQ(PixelColor(image, {column, frame.box_top + 1.0}), HeatMapColor(map, 10.0 - 10.0 / rows));
  EXPECT_EQ(PixelColor(image, {column, frame.box_top + rows / 2}), HeatMapColor(map, 5.0));
}

}  // namespace
}  // namespace valvemap::plot

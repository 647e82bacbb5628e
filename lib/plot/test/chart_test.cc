#include "plot/chart.h"

#include <gtest/gtest.h>
#include <spng.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "plot/png_file.h"
#include "tolerance.h"

namespace valvemap::plot {
namespace {

using valvemap::testing::IsNearAbsolute;

// Exact arithmetic on the layout: rounding only.
constexpr double kPixelTolerance = 1e-9;

Color PixelColor(const cv::Mat& image, PixelPoint point) {
  const cv::Vec3b bgr =
      image.at<cv::Vec3b>(static_cast<int>(std::lround(point.y)), static_cast<int>(std::lround(point.x)));
  return Color{bgr[2], bgr[1], bgr[0]};
}

// A chart with fixed axes: x 0..10 s, y 0..4 mm shown from SI metres.
Chart FixedChart() {
  Chart chart;
  chart.title = "test";
  chart.x_axis = Axis{"time t", "s", 1.0, AxisScale::kLinear, 0.0, 10.0};
  chart.y_axis = Axis{"spool x", "mm", 1e3, AxisScale::kLinear, 0.0, 4e-3};
  chart.legend = false;
  return chart;
}

TEST(ChartFrameTest, DataToPixelFollowsTheBox) {
  const Frame frame = ChartFrame(FixedChart());
  // Corners of the data range are the corners of the plot box (y grows downwards).
  const PixelPoint origin = frame.ToPixel(0.0, 0.0);
  const PixelPoint corner = frame.ToPixel(10.0, 4e-3);
  EXPECT_TRUE(IsNearAbsolute(origin.x, frame.box_left, kPixelTolerance, "left [px]"));
  EXPECT_TRUE(IsNearAbsolute(origin.y, frame.box_bottom, kPixelTolerance, "bottom [px]"));
  EXPECT_TRUE(IsNearAbsolute(corner.x, frame.box_right, kPixelTolerance, "right [px]"));
  EXPECT_TRUE(IsNearAbsolute(corner.y, frame.box_top, kPixelTolerance, "top [px]"));
  const PixelPoint middle = frame.ToPixel(2.5, 1e-3);
  EXPECT_TRUE(IsNearAbsolute(middle.x, frame.box_left + 0.25 * (frame.box_right - frame.box_left), kPixelTolerance,
                             "quarter column [px]"));
  EXPECT_TRUE(IsNearAbsolute(middle.y, frame.box_bottom - 0.25 * (frame.box_bottom - frame.box_top), kPixelTolerance,
                             "quarter row [px]"));
  EXPECT_EQ(frame.x_ticks, (std::vector<double>{0.0, 2.0, 4.0, 6.0, 8.0, 10.0}));
}

TEST(RenderChartTest, MarkerAndLineHaveTheSeriesColour) {
  Chart chart = FixedChart();
  chart.series.push_back(Series{"marker", {3.0}, {1.5e-3}, kVermillion, SeriesStyle::kMarkers});
  chart.series.push_back(Series{"line", {6.0, 9.0}, {3e-3, 3e-3}, kGreen, SeriesStyle::kLine, 3});
  const cv::Mat image = RenderChart(chart);
  const Frame frame = ChartFrame(chart);
  EXPECT_EQ(PixelColor(image, frame.ToPixel(3.0, 1.5e-3)), kVermillion);
  EXPECT_EQ(PixelColor(image, frame.ToPixel(7.5, 3e-3)), kGreen);
  // Away from any series, inside the box, the background is white.
  EXPECT_EQ(PixelColor(image, frame.ToPixel(5.0, 0.5e-3)), kWhite);
}

TEST(RenderChartTest, LogAxisPlacesDecadesEvenly) {
  Chart chart = FixedChart();
  chart.y_axis = Axis{"flow q", "m^3/s", 1.0, AxisScale::kLog, 1e-5, 1e-3};
  chart.series.push_back(Series{"", {5.0}, {1e-4}, kPurple, SeriesStyle::kMarkers});
  const Frame frame = ChartFrame(chart);
  EXPECT_TRUE(IsNearAbsolute(frame.ToPixel(5.0, 1e-4).y, 0.5 * (frame.box_top + frame.box_bottom), kPixelTolerance,
                             "row of 1e-4 [px]"));
  EXPECT_EQ(PixelColor(RenderChart(chart), frame.ToPixel(5.0, 1e-4)), kPurple);
}

TEST(RenderChartTest, AutomaticLegendAvoidsTheData) {
  // Data filling the top-right corner: the legend goes to the top-left, the first empty corner,
  // and the data there stay visible.
  Chart chart = FixedChart();
  chart.legend = true;
  for (double x = 7.0; x <= 10.0; x += 0.25) {
    chart.series.push_back(Series{"", {x, x}, {2.5e-3, 4e-3}, kGreen, SeriesStyle::kLine, 3});
  }
  chart.series.front().label = "data";
  const cv::Mat image = RenderChart(chart);
  const Frame frame = ChartFrame(chart);
  EXPECT_EQ(PixelColor(image, frame.ToPixel(8.0, 3.8e-3)), kGreen);
  // The legend's frame is grey; its top-left box starts 8 px inside the plot box.
  EXPECT_EQ(PixelColor(image, {frame.box_left + 8.0, frame.box_top + 8.0}), kGrey);
}

TEST(PngTest, SameChartSameBytesAndLossless) {
  Chart chart = FixedChart();
  chart.legend = true;
  chart.series.push_back(Series{"ramp", {0.0, 10.0}, {0.0, 4e-3}, kBlue, SeriesStyle::kLineAndMarkers});
  const cv::Mat image = RenderChart(chart);
  const std::vector<std::uint8_t> first = EncodePng(image);
  const std::vector<std::uint8_t> second = EncodePng(RenderChart(chart));
  EXPECT_EQ(first, second);
  // Decoded by libspng: the same pixels, RGB for OpenCV's BGR.
  spng_ctx* decoder = spng_ctx_new(0);
  ASSERT_EQ(spng_set_png_buffer(decoder, first.data(), first.size()), 0);
  spng_ihdr header{};
  ASSERT_EQ(spng_get_ihdr(decoder, &header), 0);
  std::size_t size = 0;
  ASSERT_EQ(spng_decoded_image_size(decoder, SPNG_FMT_RGB8, &size), 0);
  cv::Mat decoded(static_cast<int>(header.height), static_cast<int>(header.width), CV_8UC3);
  ASSERT_EQ(size, decoded.total() * decoded.elemSize());
  ASSERT_EQ(spng_decode_image(decoder, decoded.data, size, SPNG_FMT_RGB8, 0), 0);
  spng_ctx_free(decoder);
  cv::cvtColor(decoded, decoded, cv::COLOR_RGB2BGR);
  ASSERT_EQ(decoded.size(), image.size());
  EXPECT_EQ(cv::norm(decoded, image, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace valvemap::plot

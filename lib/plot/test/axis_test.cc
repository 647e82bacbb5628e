#include "plot/axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tolerance.h"

namespace valvemap::plot {
namespace {

using valvemap::testing::IsNearAbsolute;

// Pixel positions are computed in double precision from exact inputs: 1e-9 px is rounding only.
constexpr double kPixelTolerance = 1e-9;

// Known answers from Heckbert's algorithm (Graphics Gems, 1990), worked by hand.
TEST(NiceNumberTest, RoundsToOneTwoFiveTimesPowerOfTen) {
  EXPECT_EQ(NiceNumber(0.25, true), 0.2);
  EXPECT_EQ(NiceNumber(0.16, true), 0.2);
  EXPECT_EQ(NiceNumber(4.0, true), 5.0);
  EXPECT_EQ(NiceNumber(8.0, true), 10.0);
  EXPECT_EQ(NiceNumber(1.2e6, true), 1e6);
  EXPECT_EQ(NiceNumber(3.2, false), 5.0);
  EXPECT_EQ(NiceNumber(6.2, false), 10.0);
  EXPECT_EQ(NiceNumber(2.0, false), 2.0);
}

TEST(LinearTicksTest, UnitIntervalInFifths) {
  EXPECT_EQ(LinearTicks(0.0, 1.0, 5), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
}

TEST(LinearTicksTest, TicksInsideRangeAndExactDecimals) {
  // span nice(0.6) = 1, step nice(1/6) = 0.2: the multiples of 0.2 inside [0.1, 0.7].
  EXPECT_EQ(LinearTicks(0.1, 0.7, 7), (std::vector<double>{0.2, 0.4, 0.6}));
  EXPECT_EQ(LinearTicks(0.0, 6.2, 6), (std::vector<double>{0.0, 2.0, 4.0, 6.0}));
  EXPECT_EQ(LinearTicks(-0.35, 0.35, 6), (std::vector<double>{-0.2, 0.0, 0.2}));
  EXPECT_EQ(LinearTicks(0.0, 6e-4, 6), (std::vector<double>{0.0, 2e-4, 4e-4, 6e-4}));
}

TEST(LogTicksTest, DecadesWhenThreeOrMore) {
  EXPECT_EQ(LogTicks(1e-5, 1e-2), (std::vector<double>{1e-5, 1e-4, 1e-3, 1e-2}));
}

TEST(LogTicksTest, OneTwoFiveWithinShortRanges) {
  EXPECT_EQ(LogTicks(2.0, 30.0), (std::vector<double>{2.0, 5.0, 10.0, 20.0}));
}

TEST(TickLabelsTest, DecimalsFollowStep) {
  EXPECT_EQ(TickLabels({-0.2, -0.0, 0.2}, AxisScale::kLinear), (std::vector<std::string>{"-0.2", "0.0", "0.2"}));
  EXPECT_EQ(TickLabels({0.0, 5.0, 10.0}, AxisScale::kLinear), (std::vector<std::string>{"0", "5", "10"}));
  EXPECT_EQ(TickLabels({1e-5, 1e-4, 1e-3}, AxisScale::kLog), (std::vector<std::string>{"1e-05", "0.0001", "0.001"}));
}

TEST(AxisMapTest, LinearAndFlipped) {
  const AxisMap x{0.0, 10.0, AxisScale::kLinear, 100.0, 300.0};
  EXPECT_TRUE(IsNearAbsolute(x.ToPixel(2.5), 150.0, kPixelTolerance, "column [px]"));
  EXPECT_TRUE(IsNearAbsolute(x.FromPixel(150.0), 2.5, kPixelTolerance, "value"));
  const AxisMap y{0.0, 4.0, AxisScale::kLinear, 400.0, 0.0};
  EXPECT_TRUE(IsNearAbsolute(y.ToPixel(1.0), 300.0, kPixelTolerance, "row [px]"));
}

TEST(AxisMapTest, LogMapsDecadesEvenly) {
  const AxisMap x{1.0, 100.0, AxisScale::kLog, 0.0, 200.0};
  EXPECT_TRUE(IsNearAbsolute(x.ToPixel(10.0), 100.0, kPixelTolerance, "column [px]"));
  EXPECT_TRUE(IsNearAbsolute(x.FromPixel(50.0), std::sqrt(10.0), kPixelTolerance, "value"));
  EXPECT_EQ(x.ToPixel(0.0), -INFINITY);
}

TEST(ChooseRangeTest, WidensDataToTicksInPrintedUnits) {
  // 0.5..3.7 MPa: step 1 MPa, so the axis runs 0..4 MPa.
  const Axis dp{"dp", "MPa", 1e-6};
  const PrintedRange range = ChooseRange(dp, {0.5e6, 3.7e6, NAN}, 6);
  EXPECT_EQ(range.lo, 0.0);
  EXPECT_EQ(range.hi, 4.0);
  const Axis q{"q", "m^3/s", 1.0, AxisScale::kLog};
  const PrintedRange log_range = ChooseRange(q, {-1.0, 3e-5, 2e-4}, 6);
  EXPECT_EQ(log_range.lo, 1e-5);
  EXPECT_EQ(log_range.hi, 1e-3);
  const Axis fixed{"x", "mm", 1e3, AxisScale::kLinear, 0.0, 4e-3};
  const PrintedRange fixed_range = ChooseRange(fixed, {1e-3}, 6);
  EXPECT_EQ(fixed_range.lo, 0.0);
  EXPECT_EQ(fixed_range.hi, 4.0);
}

}  // namespace
}  // namespace valvemap::plot

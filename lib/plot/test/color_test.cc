#include "plot/color.h"

#include <gtest/gtest.h>

namespace valvemap::plot {
namespace {

// Endpoints of viridis as published (matplotlib _cm_listed.py: #440154 and #FDE725). OpenCV's
// table is its own 8-bit rounding of the same map: allow one count per channel.
constexpr int kChannelTolerance = 1;

void ExpectColorNear(Color actual, Color expected) {
  EXPECT_NEAR(actual.r, expected.r, kChannelTolerance);
  EXPECT_NEAR(actual.g, expected.g, kChannelTolerance);
  EXPECT_NEAR(actual.b, expected.b, kChannelTolerance);
}

TEST(ViridisColorTest, Endpoints) {
  ExpectColorNear(ViridisColor(0.0), Color{0x44, 0x01, 0x54});
  ExpectColorNear(ViridisColor(1.0), Color{0xFD, 0xE7, 0x25});
}

TEST(ViridisColorTest, ClampsOutsideUnitInterval) {
  EXPECT_EQ(ViridisColor(-3.0), ViridisColor(0.0));
  EXPECT_EQ(ViridisColor(7.0), ViridisColor(1.0));
}

TEST(ViridisColorTest, BrightnessRisesAlongTheMap) {
  // Viridis is monotone in lightness: the green channel rises from end to end.
  EXPECT_LT(ViridisColor(0.25).g, ViridisColor(0.5).g);
  EXPECT_LT(ViridisColor(0.5).g, ViridisColor(0.75).g);
}

TEST(SeriesColorTest, CyclesThePalette) {
  EXPECT_EQ(SeriesColor(0), kBlue);
  EXPECT_EQ(SeriesColor(1), kVermillion);
  EXPECT_EQ(SeriesColor(6), kBlue);
}

}  // namespace
}  // namespace valvemap::plot

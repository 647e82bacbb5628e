#include "base/number_text.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

namespace valvemap {
namespace {

// The same text as printf's "%g" for every kind of value (C locale).
TEST(NumberText, SixDigitsIsPrintfG) {
  for (const double value : {0.0, 0.0254, 1.5e-5, -3.65e7, 123456.0, 1234567.0, 1.0 / 3.0, 6.89e6}) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%g", value);
    EXPECT_EQ(SixDigits(value), expected) << value;
  }
  EXPECT_EQ(SixDigits(std::numeric_limits<double>::infinity()), "inf");
}

// "%.<digits>g" for 1 to 17 digits: the 17-digit text is the double itself.
TEST(NumberText, SignificantDigitsIsPrintfPrecisionG) {
  for (int digits = 1; digits <= 17; ++digits) {
    for (const double value : {0.0254, 1.5e-5, -3.65e7, 1.0 / 3.0, 2.54e-4}) {
      char expected[40];
      std::snprintf(expected, sizeof expected, "%.*g", digits, value);
      EXPECT_EQ(SignificantDigits(value, digits), expected) << digits << " digits of " << value;
    }
  }
}

TEST(NumberText, WithUnitJoinsTheUnitButNotForDimensionless) {
  EXPECT_EQ(WithUnit(3.45, "MPa"), "3.45 MPa");
  EXPECT_EQ(WithUnit(1.0 / 3.0, "s", 3), "0.333 s");
  EXPECT_EQ(WithUnit(0.7, ""), "0.7");
  EXPECT_EQ(WithUnit(0.7, "1"), "0.7");
  EXPECT_EQ(WithUnit(12.5, "%"), "12.5 %");
}

}  // namespace
}  // namespace valvemap

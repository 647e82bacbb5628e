#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "base/number_text.h"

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

}  // namespace
}  // namespace valvemap

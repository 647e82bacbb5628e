// Tolerance helpers for every test (STYLE.md: one place, readable messages, named tolerances).
// Use as EXPECT_TRUE(IsNearRelative(fitted, truth, kFitTolerance, "C1")); the tolerance constant
// is named at the call site with a comment saying where it comes from.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace valvemap::testing {

// |actual - expected| <= tolerance * |expected|.
inline ::testing::AssertionResult IsNearRelative(double actual, double expected, double tolerance,
                                                 const std::string& what = "value") {
  const double error = std::abs(actual - expected);
  const double allowed = tolerance * std::abs(expected);
  if (std::isfinite(actual) && error <= allowed) return ::testing::AssertionSuccess();
  std::ostringstream message;
  message.precision(17);
  message << what << " = " << actual << ", expected " << expected << " within " << tolerance * 100.0
          << " % (relative error " << (expected != 0 ? error / std::abs(expected) : error) << ")";
  return ::testing::AssertionFailure() << message.str();
}

// |actual - expected| <= tolerance (same unit as the values; say it in `what`).
inline ::testing::AssertionResult IsNearAbsolute(double actual, double expected, double tolerance,
                                                 const std::string& what = "value") {
  const double error = std::abs(actual - expected);
  if (std::isfinite(actual) && error <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream message;
  message.precision(17);
  message << what << " = " << actual << ", expected " << expected << " +- " << tolerance << " (off by " << error << ")";
  return ::testing::AssertionFailure() << message.str();
}

}  // namespace valvemap::testing

#include "log/recording_summary.h"

#include <gtest/gtest.h>

#include "log/csv_reader.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// Sums of a handful of decimal samples: a few ulp of rounding.
constexpr double kArithmeticTolerance = 1e-14;

TEST(Summarize, GivesRangeMeanDurationAndSampleRateInSi) {
  std::vector<std::string> warnings;
  const Expected<Recording> r = ParseRecording("t [ms],x [mm]\n0,1\n2,4\n4,-2\n6,5\n", "run.csv", {}, &warnings);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  const RecordingSummary s = Summarize(*r);
  EXPECT_EQ(s.rows, 4u);
  ASSERT_EQ(s.columns.size(), 2u);
  EXPECT_TRUE(IsNearRelative(s.columns[1].min, -2e-3, kArithmeticTolerance, "x min [m]"));
  EXPECT_TRUE(IsNearRelative(s.columns[1].max, 5e-3, kArithmeticTolerance, "x max [m]"));
  EXPECT_TRUE(IsNearRelative(s.columns[1].mean, 2e-3, kArithmeticTolerance, "x mean [m]"));
  // 4 samples 2 ms apart: 6 ms long, 500 Hz.
  EXPECT_TRUE(IsNearRelative(*s.duration_s, 6e-3, kArithmeticTolerance, "duration [s]"));
  EXPECT_TRUE(IsNearRelative(*s.sample_rate_hz, 500.0, kArithmeticTolerance, "rate [Hz]"));
}

TEST(Summarize, HasNoDurationWithoutATimeColumnOrRateWithOneRow) {
  std::vector<std::string> warnings;
  const Expected<Recording> untimed = ParseRecording("x [mm]\n1\n2\n", "a.csv", {}, &warnings);
  ASSERT_TRUE(untimed.has_value());
  EXPECT_FALSE(Summarize(*untimed).duration_s.has_value());
  const Expected<Recording> single = ParseRecording("t [s],x [mm]\n3,1\n", "b.csv", {}, &warnings);
  ASSERT_TRUE(single.has_value());
  EXPECT_EQ(*Summarize(*single).duration_s, 0.0);
  EXPECT_FALSE(Summarize(*single).sample_rate_hz.has_value());
}

}  // namespace
}  // namespace valvemap

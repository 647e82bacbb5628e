// The LFFC scoring rules (lffc_score.h) on synthetic records whose figures are known exactly.
#include "proof/lffc_score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tolerance.h"

namespace valvemap::proof {
namespace {

constexpr double kPeriod_s = 1e-3;
// The centred slope is exact on straight lines up to rounding of the sums (~1e-12 relative).
constexpr double kSlopeRounding = 1e-9;

LffcScoringRules Rules() {
  LffcScoringRules rules;
  rules.end_margin_rad = 0.01;
  rules.theta_min_rad = -1.0;
  rules.theta_max_rad = 1.0;
  return rules;
}

// The arm moves 5 % faster than desired from the same start: %RSRE 5 at every period; evaluated
// from 0.5 s to the last sample whose 0.2 s window fits (4 s record: 0.5 .. 3.9 s, 3401
// periods); in zone on the first 3/4 of them; drift and tip error are those of the straight lines.
TEST(ScoreLffcRecord, ConstantVelocityFivePercentFast) {
  const double w = 0.2, start = -0.5;
  std::vector<double> t, desired, measured;
  std::vector<char> zone;
  for (int k = 0; k <= 4000; ++k) {
    t.push_back(k * kPeriod_s);
    desired.push_back(start + w * t.back());
    measured.push_back(start + 1.05 * w * t.back());
    zone.push_back(static_cast<char>(k < 2200));
  }
  LffcScoreTrace trace;
  const LffcScore s = ScoreLffcRecord(t, desired, measured, zone, Rules(), &trace);
  EXPECT_EQ(s.evaluated_periods, 3401);
  EXPECT_TRUE(testing::IsNearAbsolute(s.mean_rsre_pct, 5.0, kSlopeRounding, "mean %RSRE [%]"));
  EXPECT_TRUE(testing::IsNearAbsolute(s.max_rsre_pct, 5.0, kSlopeRounding, "max %RSRE [%]"));
  // In zone for t in [0.5, 2.2): 1700 of the 3401 periods; under 90 %.
  EXPECT_DOUBLE_EQ(s.in_zone_fraction, 1700.0 / 3401.0);
  EXPECT_FALSE(s.in_zone);
  // Drift: mean of 0.05 w t over the last 100 samples (t = 3.901 .. 4.0 s).
  EXPECT_TRUE(testing::IsNearAbsolute(s.drift_rad, 0.05 * w * 3.9505, 1e-12, "drift [rad]"));
  EXPECT_TRUE(testing::IsNearAbsolute(s.tip_error_m,
                                      1.2 * std::abs(std::sin(start + 1.05 * w * 4.0) - std::sin(start + w * 4.0)),
                                      1e-12, "tip error [m]"));
  EXPECT_TRUE(testing::IsNearAbsolute(trace.desired_rad_s[2000], w, kSlopeRounding * w, "w_d [rad/s]"));
}

// Perfect tracking towards a stop at 0.81025 rad with a 0.01 rad margin: periods with the arm at or
// beyond 0.80025 rad (from sample 1601 on) are not judged; without in_zone flags the fraction is 0.
TEST(ScoreLffcRecord, NearTheStopsAndWithoutFlags) {
  LffcScoringRules rules = Rules();
  rules.theta_max_rad = 0.81025;
  std::vector<double> t, angle;
  for (int k = 0; k <= 2000; ++k) {
    t.push_back(k * kPeriod_s);
    angle.push_back(k * 0.0005);  // 0.5 rad/s
  }
  const LffcScore s = ScoreLffcRecord(t, angle, angle, {}, rules);
  EXPECT_EQ(s.evaluated_periods, 1101);  // samples 500 .. 1600
  EXPECT_TRUE(testing::IsNearAbsolute(s.mean_rsre_pct, 0.0, kSlopeRounding, "mean %RSRE [%]"));
  EXPECT_EQ(s.in_zone_fraction, 0.0);
  EXPECT_FALSE(s.in_zone);
  EXPECT_EQ(s.drift_rad, 0.0);
}

}  // namespace
}  // namespace valvemap::proof

#include "signal/steady_window.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

// A staircase like the thesis static test (Sec. 3.2.1): 3 spool positions x 4 load increments,
// each held 10 s at 100 Hz, with sensor noise, a first-order transient after each step and one
// flow-meter spike per hold.
struct Staircase {
  std::vector<double> t, x, dp, q;
  std::vector<double> x_true, dp_true, q_true;  // per hold
};

Staircase MakeStaircase() {
  constexpr double kRate_Hz = 100.0;
  constexpr double kHold_s = 10.0;
  constexpr double kXNoise_m = 1e-6;
  constexpr double kDpNoise_Pa = 1e4;
  constexpr double kQNoiseRel = 0.015;
  std::mt19937_64 rng(20261212);  // fixed seed: deterministic test data
  std::normal_distribution<double> unit(0.0, 1.0);
  Staircase s;
  double t = 0.0, dp_prev = 0.0;
  for (double x : {1e-4, 2e-4, 3e-4}) {
    for (double dp : {1e6, 2e6, 3e6, 4e6}) {
      const double q = 2e-3 * x * std::sqrt(dp);
      s.x_true.push_back(x);
      s.dp_true.push_back(dp);
      s.q_true.push_back(q);
      for (int k = 0; k < static_cast<int>(kHold_s * kRate_Hz); ++k, t += 1.0 / kRate_Hz) {
        const double settle = std::exp(-k / 20.0);  // 0.2 s transient
        const double dp_k = dp + (dp_prev - dp) * settle;
        s.t.push_back(t);
        s.x.push_back(x + kXNoise_m * unit(rng));
        s.dp.push_back(dp_k + kDpNoise_Pa * unit(rng));
        const double spike = (k == 500) ? 1.5 : 1.0;  // one meter spike per hold
        s.q.push_back(spike * q * (1.0 + kQNoiseRel * unit(rng)));
      }
      dp_prev = dp;
    }
  }
  return s;
}

TEST(SteadyWindowTest, FindsEveryHoldWithItsMean) {
  const Staircase s = MakeStaircase();
  const auto windows = FindSteadyWindows(s.t, s.x, s.dp, s.q, SteadyWindowOptions{});
  ASSERT_EQ(windows.size(), s.x_true.size());
  // Mean of ~800 samples: x noise 1 um / sqrt(800) ~ 0.04 um; allow 0.5 um.
  constexpr double kXMeanTolerance_m = 5e-7;
  // dP: 10 kPa noise / sqrt(800) ~ 0.4 kPa plus the transient tail after settling: 5 kPa.
  constexpr double kDpMeanTolerance_Pa = 5e3;
  // Q: 1.5 % / sqrt(800) ~ 0.05 % plus one 50 % spike in 800 samples (0.06 %): 0.3 %.
  constexpr double kQMeanTolerance = 3e-3;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    EXPECT_TRUE(IsNearAbsolute(windows[i].x_mean_m, s.x_true[i], kXMeanTolerance_m, "x mean m"));
    EXPECT_TRUE(IsNearAbsolute(windows[i].dp_mean_Pa, s.dp_true[i], kDpMeanTolerance_Pa, "dP mean Pa"));
    EXPECT_TRUE(IsNearRelative(windows[i].q_mean_m3_per_s, s.q_true[i], kQMeanTolerance, "Q mean"));
    // The window starts once the 0.2 s transient is inside the 0.05 MPa tolerance (~0.6 s,
    // 60 samples), then drops 20 % as settling: between 700 and 800 of the 1000 samples.
    EXPECT_GE(windows[i].count, 700u);
    EXPECT_LE(windows[i].count, 800u);
  }
  // Spread of x is the LVDT noise, 1 um, within 10 % for 800 samples.
  constexpr double kSpreadTolerance = 0.1;
  EXPECT_TRUE(IsNearRelative(windows[0].x_spread_m, 1e-6, kSpreadTolerance, "x spread m"));
}

TEST(SteadyWindowTest, DropsHoldsShorterThanTheMinimum) {
  const Staircase s = MakeStaircase();
  SteadyWindowOptions options;
  options.min_duration_s = 9.0;  // longer than the 8 s averaged part of every 10 s hold
  EXPECT_TRUE(FindSteadyWindows(s.t, s.x, s.dp, s.q, options).empty());
}

TEST(SteadyWindowTest, ValidateRejectsBadOptions) {
  SteadyWindowOptions options;
  options.settle_fraction = 1.0;
  const auto result = options.Validate();
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "steady window: settle fraction must be in [0, 1)");
}

}  // namespace
}  // namespace valvemap

// Synthetic recordings with a known truth for the zone tests: a valve map that is exact below
// a pressure drop and 25 % low above it, so the true zone is known analytically.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "log/recording.h"
#include "orifice/modified_orifice.h"

namespace valvemap::testing {

// The model under test: Q = C4 x sqrt(dp) (eq 3.8 with only C4), C4 = 1e-4 m^2/(s Pa^0.5):
// 0.32e-3 m^3/s at x = 1.6 mm, dp = 4 MPa, like the thesis's working range.
inline ModifiedOrifice SyntheticModel() {
  ModifiedOrifice model;
  model.c = {0.0, 0.0, 0.0, 1e-4, 0.0, 0.0};
  return model;
}

// The "true" law: the model below kBreakPressure, 1.25 x the model above. There the model's
// %RSRE (eq 3.15) is 100 * 0.25 / 1.25 = 20 %, below it 0 %: with a 10 % threshold the true
// zone is exactly dp < kBreakPressure.
inline constexpr double kBreakPressure = 3e6;  // [Pa]
inline constexpr double kHighFactor = 1.25;
inline double TrueFlow(double x_m, double dp_Pa) {
  const double model = SyntheticModel().Flow(x_m, dp_Pa);
  return dp_Pa < kBreakPressure ? model : kHighFactor * model;
}

inline Column MakeColumn(const std::string& name, Role role, Quantity quantity, std::vector<double> values) {
  Column column;
  column.header = name;
  column.name = name;
  column.unit = Unit{"", quantity, 1.0, 0.0};
  column.role = role;
  column.values = std::move(values);
  return column;
}

inline Recording MakeRecording(const std::string& source, std::vector<double> t, std::vector<double> x,
                               std::vector<double> dp, std::vector<double> q) {
  Recording recording;
  recording.source = source;
  recording.rows = x.size();
  if (!t.empty()) recording.columns.push_back(MakeColumn("t", Role::kTime, Quantity::kTime, std::move(t)));
  recording.columns.push_back(MakeColumn("x", Role::kSpool, Quantity::kLength, std::move(x)));
  recording.columns.push_back(MakeColumn("dp", Role::kPressureDrop, Quantity::kPressure, std::move(dp)));
  recording.columns.push_back(MakeColumn("q", Role::kFlow, Quantity::kFlow, std::move(q)));
  return recording;
}

// Relative flow-meter noise of the synthetic recordings (1 %, Gaussian, seeded).
inline constexpr double kFlowNoise = 0.01;
inline constexpr double kSamplePeriod = 0.01;  // 100 Hz [s]

// A static run: spool held at x_m, pressure drop ramped slowly and linearly from dp_lo to dp_hi
// over `duration` s (a fixed-spool, variable-pressure test, Sec. 3.3.1).
inline Recording StaticRun(const std::string& source, double x_m, double dp_lo, double dp_hi, double duration,
                           unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, kFlowNoise);
  std::vector<double> t, x, dp, q;
  const int n = static_cast<int>(duration / kSamplePeriod);
  for (int i = 0; i < n; ++i) {
    const double p = dp_lo + (dp_hi - dp_lo) * i / (n - 1);
    t.push_back(i * kSamplePeriod);
    x.push_back(x_m);
    dp.push_back(p);
    q.push_back(TrueFlow(x_m, p) * (1.0 + noise(rng)));
  }
  return MakeRecording(source, t, x, dp, q);
}

// A dynamic run: spool x = x0 + a sin(2 pi f t), dp constant, measured flow the true law
// delayed by `delay` s (the line between valve and cylinder), with noise.
inline Recording SinusoidRun(const std::string& source, double x0, double amplitude, double f, double dp_Pa,
                             double delay, double duration, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, kFlowNoise);
  std::vector<double> t, x, dp, q;
  const int n = static_cast<int>(duration / kSamplePeriod);
  const auto spool = [&](double time) { return x0 + amplitude * std::sin(2 * std::numbers::pi * f * time); };
  for (int i = 0; i < n; ++i) {
    const double time = i * kSamplePeriod;
    t.push_back(time);
    x.push_back(spool(time));
    dp.push_back(dp_Pa);
    q.push_back(TrueFlow(spool(time - delay), dp_Pa) * (1.0 + noise(rng)));
  }
  return MakeRecording(source, t, x, dp, q);
}

}  // namespace valvemap::testing

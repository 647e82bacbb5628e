// Synthetic static-flow data whose true law is eq 3.8, for the orifice tests and benchmarks.
// Truth: the thesis large-flow set S_optimized (Sec. 3.2.3) over the range where it gives the
// thesis's 0..6e-4 m^3/s: x = 0.02..0.28 mm (14 positions), dP = 0.5..6.9 MPa (9 steps of
// 0.8 MPa). Noise: multiplicative Gaussian on Q, plus rare flow-meter spikes. Fixed seeds.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "log/csv_writer.h"
#include "orifice/flow_points.h"
#include "orifice/modified_orifice.h"
#include "orifice/thesis_coefficients.h"

namespace valvemap::testing {

struct SyntheticFlowOptions {
  std::array<double, 6> truth = thesis::kOptimizedCoefficients;
  std::vector<double> x_m = GridX();
  std::vector<double> dp_Pa = GridDp();
  double noise_rel = 0.015;         // 1.5 % of reading (the map-fit acceptance figure)
  double spike_probability = 1e-3;  // per sample
  double spike_factor = 1.5;        // a spike reads 50 % high
  std::uint64_t seed = 4;           // recorded noise seed (any fixed value)

  static std::vector<double> GridX() {
    std::vector<double> x;
    for (int i = 1; i <= 14; ++i) x.push_back(2e-5 * i);
    return x;
  }
  static std::vector<double> GridDp() {
    std::vector<double> dp;
    for (int i = 0; i < 9; ++i) dp.push_back(0.5e6 + 0.8e6 * i);
    return dp;
  }
};

// A meter reading of the true flow q with the noise and spikes of `o`.
inline double NoisyReading(const SyntheticFlowOptions& o, double q, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double noisy = q * (1.0 + o.noise_rel * unit(rng));
  return uniform(rng) < o.spike_probability ? noisy * o.spike_factor : noisy;
}

inline double NoisyFlow(const SyntheticFlowOptions& o, double x, double dp, std::mt19937_64& rng) {
  return NoisyReading(o, ModifiedOrificeFlow(o.truth, x, dp), rng);
}

// n samples cycling over the full x-by-dP grid, each a point of its own (--samples).
inline FlowPoints MakeSyntheticSamples(const SyntheticFlowOptions& o, std::size_t n) {
  std::mt19937_64 rng(o.seed);
  FlowPoints points;
  points.Reserve(n);
  const std::size_t grid = o.x_m.size() * o.dp_Pa.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = o.x_m[(i % grid) / o.dp_Pa.size()];
    const double dp = o.dp_Pa[i % o.dp_Pa.size()];
    points.AddSample(x, dp, NoisyFlow(o, x, dp, rng));
  }
  return points;
}

// n samples with the spool moving continuously, so no two x readings repeat: x sweeps the
// grid's x range as a triangle wave of 1000 samples a period, stepped by an irrational fraction
// of a sample so the sweeps interleave, and dP cycles over the grid's pressures.
inline FlowPoints MakeContinuousSamples(const SyntheticFlowOptions& o, std::size_t n) {
  std::mt19937_64 rng(o.seed);
  FlowPoints points;
  points.Reserve(n);
  const double x_low = o.x_m.front(), x_high = o.x_m.back();
  const double golden = 0.6180339887498949;  // sweep offset per period, in periods
  for (std::size_t i = 0; i < n; ++i) {
    const double phase = std::fmod(static_cast<double>(i) / 1000.0 * (1.0 + golden / 1000.0), 1.0);
    const double x = x_low + (x_high - x_low) * (phase < 0.5 ? 2.0 * phase : 2.0 - 2.0 * phase);
    const double dp = o.dp_Pa[i % o.dp_Pa.size()];
    points.AddSample(x, dp, NoisyFlow(o, x, dp, rng));
  }
  return points;
}

// A static-flow recording as the rig writes it (thesis Sec. 3.2.1) of any flow law
// `law(x_m, dp_Pa)` [m^3/s]: each grid point of `o` held `hold_s` at `rate_Hz` with the noise
// and spikes of `o`, CSV text with t [s], x [mm], dP [MPa], Q [L/min].
template <typename Law>
std::string MakeRecordingOfLaw(const Law& law, const std::string& procedure, const SyntheticFlowOptions& o,
                               double hold_s, double rate_Hz) {
  std::mt19937_64 rng(o.seed);
  OutputColumn t{"t", "s", {}}, x{"x", "mm", {}}, dp{"dP", "MPa", {}}, q{"Q", "L/min", {}};
  double time = 0.0;
  for (double xv : o.x_m) {
    for (double dpv : o.dp_Pa) {
      const double truth = law(xv, dpv);
      for (int k = 0; k < static_cast<int>(hold_s * rate_Hz); ++k, time += 1.0 / rate_Hz) {
        t.values.push_back(time);
        x.values.push_back(xv);
        dp.values.push_back(dpv);
        q.values.push_back(NoisyReading(o, truth, rng));
      }
    }
  }
  return FormatRecording({{"procedure", procedure}}, {t, x, dp, q});
}

// The same with eq 3.8 at `o.truth` as the law.
inline std::string MakeSyntheticRecording(const SyntheticFlowOptions& o, double hold_s, double rate_Hz) {
  return MakeRecordingOfLaw([&](double x, double dp) { return ModifiedOrificeFlow(o.truth, x, dp); },
                            "static-flow (synthetic, eq 3.8 truth)", o, hold_s, rate_Hz);
}

}  // namespace valvemap::testing

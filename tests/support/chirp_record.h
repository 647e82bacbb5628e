// A known second-order-plus-dead-time system driven by a logarithmic chirp, with white output
// noise of a stated fraction of the noise-free output's RMS, for the frequency-response tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "signal/noise_source.h"
#include "stage/lti_simulation.h"

namespace valvemap::testing {

struct ChirpRecord {
  std::vector<double> u, y;
  double ts_s;
};

// u = sin(phase) of a log chirp f0 -> f1 over `duration_s` (instantaneous frequency
// f0 (f1/f0)^(t/T)); y = g u delayed by delay_s, plus noise_fraction x RMS(y) x N(0, 1).
// The simulation holds each interval's midpoint value u(t_k + ts/2) (lti_simulation.h holds
// its input over the interval): the response is then that of the continuous chirp to O(ts^2),
// where holding u(t_k) would add the hold's half-sample lag to the analytic phase.
inline ChirpRecord SimulateChirp(const TransferFunction& g, double delay_s, double ts_s, double duration_s,
                                 double f0_hz, double f1_hz, double noise_fraction, std::uint64_t seed) {
  ChirpRecord record{{}, {}, ts_s};
  const auto n = static_cast<std::size_t>(std::llround(duration_s / ts_s));
  const double k = std::log(f1_hz / f0_hz) / duration_s;
  const auto chirp = [&](double t) { return std::sin(2.0 * std::numbers::pi * f0_hz * std::expm1(k * t) / k); };
  std::vector<double> held;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * ts_s;
    record.u.push_back(chirp(t));
    held.push_back(chirp(t + 0.5 * ts_s));
  }
  record.y = SimulateResponse(g, held, ts_s, delay_s, 0.0);
  double power = 0.0;
  for (const double v : record.y) power += v * v;
  const double sigma = noise_fraction * std::sqrt(power / static_cast<double>(n));
  NoiseSource noise(seed, 0);
  for (double& v : record.y) v += sigma * noise.Normal();
  return record;
}

}  // namespace valvemap::testing

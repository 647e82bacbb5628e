// A position transducer (LVDT) reading for tests: the true position plus white Gaussian noise,
// rounded to the converter's step, sampled at a fixed rate from a fixed seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace valvemap::testing {

struct SampledLvdt {
  double noise_m = 10e-6;  // sigma of the white noise
  double step_m = 5e-6;    // quantisation step (0: none)
  double rate_Hz = 100.0;
  std::uint64_t seed = 1;

  // sqrt(noise^2 + step^2 / 12): what a noise estimate should read (quantisation as white).
  double EffectiveNoise() const { return std::sqrt(noise_m * noise_m + step_m * step_m / 12.0); }

  // Times [s] and readings [m] of `position_m(t)` for `duration_s`.
  void Sample(const std::function<double(double)>& position_m, double duration_s, std::vector<double>* t_s,
              std::vector<double>* x_m) const {
    std::mt19937_64 random(seed);
    std::normal_distribution<double> noise(0.0, noise_m);
    const auto n = static_cast<long>(std::lround(duration_s * rate_Hz)) + 1;
    for (long k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / rate_Hz;
      double x = position_m(t) + noise(random);
      if (step_m > 0.0) x = step_m * std::round(x / step_m);
      t_s->push_back(t);
      x_m->push_back(x);
    }
  }
};

}  // namespace valvemap::testing

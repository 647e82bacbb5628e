// Reproducible noise: the virtual rig's sensors and the parametric bootstrap of the map fit.
//
// std::mt19937_64 is specified bit for bit by the C++ standard, but std::normal_distribution is
// not (libstdc++ and libc++ give different numbers), so the normal deviates come from our own
// documented transform: uniform u in (0, 1) = ((engine() >> 11) + 0.5) 2^-53, then Box-Muller,
// z0 = sqrt(-2 ln u1) cos(2 pi u2), z1 = sqrt(-2 ln u1) sin(2 pi u2), used in that order. The
// same seed therefore gives the same numbers with any standard library on the same libm.
#pragma once

#include <cstdint>
#include <random>

namespace valvemap {

class NoiseSource {
 public:
  // Seeded through std::seed_seq{seed, stream}: one independent stream per run of a procedure.
  NoiseSource(std::uint64_t seed, std::uint64_t stream);

  double Uniform();  // in (0, 1)
  double Normal();   // standard normal

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace valvemap

#include "signal/noise_source.h"

#include <cmath>
#include <numbers>

namespace valvemap {

NoiseSource::NoiseSource(std::uint64_t seed, std::uint64_t stream) {
  // seed_seq takes 32-bit words: split both 64-bit values so that every bit counts.
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  engine_.seed(sequence);
}

double NoiseSource::Uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

double NoiseSource::Normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(Uniform()));
  const double angle = 2.0 * std::numbers::pi * Uniform();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

}  // namespace valvemap

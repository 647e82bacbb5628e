#include "signal/motion_margins.h"

#include <cmath>
#include <limits>

#include "base/error.h"

namespace valvemap {

MotionMargins TrustedMotion(std::span<const double> velocity, double velocity_noise, int half_window) {
  VALVEMAP_CHECK(half_window >= 1 && velocity_noise >= 0.0);
  const std::size_t n = velocity.size();
  const auto h = static_cast<std::size_t>(half_window);
  const std::size_t margin = 2 * h + 1;  // one window
  const double still = kStillVelocitySigmas * velocity_noise;

  // Events: still samples and the second sample of every sign change between moving samples.
  std::vector<bool> event(n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (std::abs(velocity[k]) <= still) {
      event[k] = true;
    } else if (k > 0 && std::abs(velocity[k - 1]) > still && (velocity[k] < 0.0) != (velocity[k - 1] < 0.0)) {
      event[k] = true;
    }
  }
  // Distance to the nearest event, by a forward and a backward pass.
  constexpr std::size_t kFar = std::numeric_limits<std::size_t>::max() / 2;
  std::vector<std::size_t> distance(n, kFar);
  std::size_t since = kFar;
  for (std::size_t k = 0; k < n; ++k) {
    since = event[k] ? 0 : since + 1;
    distance[k] = since;
  }
  since = kFar;
  for (std::size_t k = n; k-- > 0;) {
    since = event[k] ? 0 : since + 1;
    distance[k] = std::min(distance[k], since);
  }

  MotionMargins margins;
  margins.keep.assign(n, true);
  for (std::size_t k = 0; k < n; ++k) {
    if (k < h || k + h >= n) {
      margins.keep[k] = false;
      ++margins.dropped_ends;
    } else if (distance[k] <= margin) {
      margins.keep[k] = false;
      ++margins.dropped_events;
    }
  }
  return margins;
}

}  // namespace valvemap

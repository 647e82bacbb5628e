#include "export/map_adaptation.h"

#include <cmath>
#include <cstdlib>

namespace valvemap {

Expected<void> MapAdaptationOptions::Validate() const {
  if (!(bound > 0.0 && bound < 1.0)) return UsageError("--adapt-bound: expected a fraction in (0, 1), e.g. 20%");
  if (!(forgetting > 0.0 && forgetting <= 1.0)) return UsageError("--forgetting: expected a factor in (0, 1]");
  if (!(covariance_initial > 0.0 && std::isfinite(covariance_initial))) {
    return UsageError("--covariance-initial: expected a positive number");
  }
  if (!(covariance_max >= 4.0 * covariance_initial && std::isfinite(covariance_max))) {
    return UsageError("--covariance-max: expected at least 4 x --covariance-initial");
  }
  if (!(common_drift >= 0.0 && std::isfinite(common_drift))) {
    return UsageError("--common-drift: expected a variance >= 0");
  }
  if (!(steady_window_s > 0.0 && std::isfinite(steady_window_s))) {
    return UsageError("--steady-window-s: expected a positive time");
  }
  if (!(steady_tolerance > 0.0 && steady_tolerance < 1.0)) {
    return UsageError("--steady-tolerance: expected a fraction in (0, 1)");
  }
  return {};
}

vm_map_update_config MapAdaptationOptions::Config() const {
  return {forgetting, bound, covariance_initial, covariance_max, common_drift};
}

vm_steady_flow_gate MapAdaptationOptions::Gate() const { return {steady_window_s, steady_tolerance}; }

Expected<double> ParseFraction(const std::string& text, const std::string& flag) {
  const bool percent = !text.empty() && text.back() == '%';
  const std::string number = percent ? text.substr(0, text.size() - 1) : text;
  char* end = nullptr;
  const double value = number.empty() ? NAN : std::strtod(number.c_str(), &end);
  if (!std::isfinite(value) || end != number.c_str() + number.size()) {
    return UsageError(flag + ": expected a fraction (0.2) or a percentage (20%), got \"" + text + "\"");
  }
  return percent ? value / 100.0 : value;
}

}  // namespace valvemap

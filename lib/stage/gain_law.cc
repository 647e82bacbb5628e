#include "stage/gain_law.h"

#include <cmath>
#include <cstdio>
#include <numeric>

#include "base/error.h"

namespace valvemap {

std::vector<double> SupplySettings(std::span<const double> supplies_Pa) {
  std::vector<double> first, sum;
  std::vector<int> count;
  std::vector<std::size_t> setting(supplies_Pa.size());
  for (std::size_t i = 0; i < supplies_Pa.size(); ++i) {
    std::size_t s = 0;
    while (s < first.size() && !(std::abs(supplies_Pa[i] - first[s]) <= kSameSupplyFraction * std::abs(first[s]))) ++s;
    if (s == first.size()) {
      first.push_back(supplies_Pa[i]);
      sum.push_back(0.0);
      count.push_back(0);
    }
    sum[s] += supplies_Pa[i];
    ++count[s];
    setting[i] = s;
  }
  std::vector<double> settings(supplies_Pa.size());
  for (std::size_t i = 0; i < supplies_Pa.size(); ++i) settings[i] = sum[setting[i]] / count[setting[i]];
  return settings;
}

Identifiability GainLawIdentifiability(std::span<const double> supplies_Pa) {
  VALVEMAP_CHECK(!supplies_Pa.empty());
  const std::vector<double> settings = SupplySettings(supplies_Pa);
  const double mean = std::accumulate(settings.begin(), settings.end(), 0.0) / static_cast<double>(settings.size());
  // dK/d(a Ps_mean) = Ps / Ps_mean, dK/db = 1: the columns in units of the gain.
  Eigen::MatrixXd jtj = Eigen::MatrixXd::Zero(2, 2);
  for (double ps : settings) {
    const Eigen::Vector2d row(mean != 0.0 ? ps / mean : 0.0, 1.0);
    jtj += row * row.transpose();
  }
  return CheckIdentifiability(jtj, {"a", "b"});
}

std::string NotSeparableText(const std::string& run_kind, double supply_Pa, double gain_Pa_per_V) {
  char pressure[32], gain[32];
  std::snprintf(pressure, sizeof pressure, "%#.3g MPa", supply_Pa * 1e-6);
  std::snprintf(gain, sizeof gain, "%#.3g Pa/V", gain_Pa_per_V);
  return "a and b are not separable: every " + run_kind + " is at Ps = " + pressure + "; K_p(" + pressure +
         ") = " + gain + " is determined";
}

}  // namespace valvemap

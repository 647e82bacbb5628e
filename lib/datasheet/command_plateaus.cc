#include "datasheet/command_plateaus.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace valvemap::datasheet {
namespace {

// Two samples hold the same command when they agree to the 7 significant digits valvesim
// writes (and well below any command step a rig would use).
bool SameCommand(double a, double b) { return std::abs(a - b) <= 1e-9 + 1e-6 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

Expected<std::vector<CommandPlateau>> FindCommandPlateaus(const Recording& recording) {
  const std::span<const double> v = recording.Values(Role::kVoltage);
  std::vector<CommandPlateau> plateaus;
  std::size_t begin = 0;
  for (std::size_t i = 1; i <= v.size(); ++i) {
    if (i < v.size() && SameCommand(v[i], v[begin])) continue;
    if (i - begin < kMinPlateauSamples) {
      std::ostringstream message;
      message << recording.CellLocation(begin, Role::kVoltage)
              << ": expected a command staircase, each step held for at least " << kMinPlateauSamples
              << " samples, got " << (i - begin) << " at v = " << v[begin] << " V";
      return BadInput(message.str());
    }
    CommandPlateau p;
    p.begin = begin;
    p.end = i;
    p.settled = i - std::max<std::size_t>(
                        1, static_cast<std::size_t>(std::floor(kSettledFraction * static_cast<double>(i - begin))));
    p.command_V = v[begin];
    p.direction = plateaus.empty() ? 0 : (v[begin] > plateaus.back().command_V ? 1 : -1);
    plateaus.push_back(p);
    begin = i;
  }
  if (plateaus.size() < 2) {
    return BadInput(recording.source + ": expected a command staircase (at least two held steps of v), got " +
                    std::to_string(plateaus.size()));
  }
  return plateaus;
}

double SettledMedian(std::span<const double> values, const CommandPlateau& plateau) {
  std::vector<double> settled(values.begin() + static_cast<std::ptrdiff_t>(plateau.settled),
                              values.begin() + static_cast<std::ptrdiff_t>(plateau.end));
  const std::size_t n = settled.size();
  std::nth_element(settled.begin(), settled.begin() + static_cast<std::ptrdiff_t>(n / 2), settled.end());
  const double upper = settled[n / 2];
  if (n % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(settled.begin(), settled.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}

std::vector<double> SettledMedians(std::span<const double> values, const std::vector<CommandPlateau>& plateaus) {
  std::vector<double> medians;
  for (const CommandPlateau& p : plateaus) medians.push_back(SettledMedian(values, p));
  return medians;
}

}  // namespace valvemap::datasheet

// The steps of a command staircase (valvesim flow-triangle, pressure-gain, internal-leakage, or
// a rig's own quasi-static triangle): runs of samples with the command held, each reduced to the
// medians of its settled part. The median, not the mean: the flow meter's spikes (one sample in
// two thousand) must not move a step's value.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap::datasheet {

// One held step: samples [begin, end), the settled ones [settled, end).
struct CommandPlateau {
  std::size_t begin = 0;
  std::size_t settled = 0;
  std::size_t end = 0;
  double command_V = 0.0;
  int direction = 0;  // +1 the command rose into this step, -1 it fell, 0 the first step
};

// The settled part of a step is its last third: the main stage's time constant (~4.9 s, eqs
// 2.34-2.35) leaves under 8 % of a step's travel there with the 15 s holds of valvesim.
inline constexpr double kSettledFraction = 1.0 / 3.0;
// A step needs this many samples (its settled third at least one).
inline constexpr std::size_t kMinPlateauSamples = 3;

// The steps of `recording`'s command (role v). kBadInput error with file:line:column of the
// first sample of a step shorter than kMinPlateauSamples, or naming the file when it has fewer
// than two steps.
Expected<std::vector<CommandPlateau>> FindCommandPlateaus(const Recording& recording);

// The median of `values` over a step's settled samples.
double SettledMedian(std::span<const double> values, const CommandPlateau& plateau);

// The medians of `values` for every step.
std::vector<double> SettledMedians(std::span<const double> values, const std::vector<CommandPlateau>& plateaus);

}  // namespace valvemap::datasheet

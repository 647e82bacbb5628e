// Features of step tests: the plateaus of a piecewise-constant command (staircase tests), and
// the response features that start a dynamic fit and screen out records that cannot be fitted
// (gain, 63 % time, whether the response settled).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"

namespace valvemap {

// A run of samples [begin, end) over which the command stays within a tolerance of `level`.
struct InputPlateau {
  std::size_t begin = 0;
  std::size_t end = 0;
  double level = 0.0;  // mean command over the plateau, unit of the command
};

// Plateaus of `u`: a new plateau starts where u leaves the current one's first value by more
// than `tolerance` (unit of u). Plateaus shorter than `min_samples` are dropped (ramps give none).
std::vector<InputPlateau> FindInputPlateaus(std::span<const double> u, double tolerance, std::size_t min_samples);

struct StepFeatureOptions {
  double settle_window_fraction = 0.1;  // last part of the record averaged as the final value
  double settle_tolerance = 0.02;       // allowed drift over the settle window, fraction of the step
                                        // (or three standard errors of the noise, if larger)
  double flat_tolerance = 1e-9;         // |dy| below this fraction of max |y| (or absolute 1e-12) is flat

  Expected<void> Validate() const;
};

struct StepFeatures {
  std::size_t step_index = 0;   // first sample at the new command level
  double step_time_s = 0.0;     // relative to the record start
  double initial_input = 0.0;   // mean command before the step, unit of u
  double input_change = 0.0;    // du, unit of u
  double initial_output = 0.0;  // mean before the step, unit of y
  double final_output = 0.0;    // mean over the settle window
  double gain = 0.0;            // dy / du
  double t63_s = 0.0;           // time from the step to 63.2 % of dy (one time constant for a first-order response)
  double drift_fraction = 0.0;  // change over the settle window / dy
};

// Features of a single step in `u` (the split that best separates two input levels) and the
// response `y`, sampled every ts_s. kBadInput errors, with `source` in front:
//   "<source>: no step in the input (the command is flat)"
//   "<source>: the response is flat (no output change after the step)"
//   "<source>: the response never reaches 63 % of its change: the record is shorter than the time constant"
//   "<source>: the response is still rising at the end: the record (N s after the step) is shorter than the time
//   constant"
//   "<source>: the response does not settle within the record (drift N % of the step over the last M s)"
Expected<StepFeatures> ExtractStepFeatures(std::span<const double> u, std::span<const double> y, double ts_s,
                                           const std::string& source, const StepFeatureOptions& options = {});

}  // namespace valvemap

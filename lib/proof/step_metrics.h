// Figures of a sampled step response (the MRC spool steps, thesis Sec. 2.3, Figs. 2.31-2.33):
// rise time, overshoot, steady-state error and settling time, read from the record itself.
#pragma once

#include <optional>
#include <span>

namespace valvemap::proof {

struct StepMetrics {
  double final_value = 0.0;             // mean over the last `final_fraction` of the record (unit of y)
  double rise_time_s = 0.0;             // 10 % -> 90 % of the change to final_value (first crossings)
  double overshoot_pct = 0.0;           // (max beyond final) / change, % (0 when it never passes it)
  double steady_state_error_pct = 0.0;  // (command - final) / command step, %
  double settling_time_s = 0.0;         // from the step to the last sample outside +-band of final
  bool rose = false;                    // the response reached 90 % of its change (rise time valid)
};

// `t_s` and `y` sampled alike; the step of size `step` (unit of y) is applied at `step_time_s`
// from `initial` (the response's value before it). `band` is the settling band as a fraction of
// the change (2 %: thesis settling times are 2 % times). Samples before the step are ignored.
// Precondition: t_s.size() == y.size() >= 2, step != 0, final_fraction in (0, 1).
StepMetrics MeasureStep(std::span<const double> t_s, std::span<const double> y, double step_time_s, double initial,
                        double step, double band = 0.02, double final_fraction = 0.1);

// The step of a commanded record: the first sample whose command differs from the first one.
struct CommandStep {
  std::size_t index = 0;  // first sample of the new command
  double time_s = 0.0;    // t_s[index]
  double initial = 0.0;   // command before it (the response's value at rest)
  double step = 0.0;      // new command - initial
};
// nullopt when the command never changes. Precondition: t_s.size() == command.size().
std::optional<CommandStep> FindCommandStep(std::span<const double> t_s, std::span<const double> command);

// MeasureStep of `y` for the step FindCommandStep finds in `command` (the live spool steps and
// recorded ones, `valvesim score-step`, are read alike). nullopt when the command never changes.
std::optional<StepMetrics> MeasureCommandedStep(std::span<const double> t_s, std::span<const double> command,
                                                std::span<const double> y);

}  // namespace valvemap::proof

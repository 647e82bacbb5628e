// Axes of a figure: what an axis shows (name, unit, scale, range), its tick values and labels,
// and the map from data values to pixels.
//
// Data given to lib/plot are in SI, like everything inside valvemap; an axis converts them to
// the unit it prints (Axis::unit, Axis::unit_per_si) only for ticks and labels, so a figure of
// pressures in Pa can be labelled in MPa.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace valvemap::plot {

enum class AxisScale { kLinear, kLog };

struct Axis {
  std::string name = {};     // "pressure drop dp"
  std::string unit = {};     // printed unit: "MPa" (required; "1" or "%" for pure numbers)
  double unit_per_si = 1.0;  // printed value = SI value * unit_per_si (1e-6 for Pa -> MPa)
  AxisScale scale = AxisScale::kLinear;
  std::optional<double> min = std::nullopt;  // SI; from the data when absent (widened to nice ticks)
  std::optional<double> max = std::nullopt;  // SI

  // "pressure drop dp [MPa]".
  std::string Label() const;
};

// A "nice" number close to `value` > 0: 1, 2, 5 or 10 times a power of ten (Heckbert, "Nice
// numbers for graph labels", Graphics Gems, 1990). `round`: nearest such number; otherwise the
// smallest not below `value`.
double NiceNumber(double value, bool round);

// Tick values for a linear axis over [lo, hi] (lo < hi): multiples of a nice step chosen so that
// about `target_count` ticks fall inside, all within [lo, hi] (to 1e-9 of the step). Values are
// rounded to the step (0.3, not 0.30000000000000004). E.g. (0, 1, 5) -> 0, 0.2, ..., 1.
std::vector<double> LinearTicks(double lo, double hi, int target_count);

// The step LinearTicks uses for the same arguments.
double LinearTickStep(double lo, double hi, int target_count);

// Tick values for a log axis over [lo, hi] (0 < lo < hi): the powers of ten inside; when fewer
// than three fall inside, also 2x and 5x each power of ten. E.g. (1e-5, 1e-2) -> 1e-5 ... 1e-2.
std::vector<double> LogTicks(double lo, double hi);

// Labels for `ticks` (printed units): for a linear axis fixed-point with as many decimals as the
// step needs ("0.2", "1.5"), "%g" style when that would be unreadable (steps below 1e-3 or
// values from 1e5 on); for a log axis "%g" ("0.001", "1e-05"). Negative zero prints "0".
std::vector<std::string> TickLabels(const std::vector<double>& ticks, AxisScale scale);

// Maps data values on one axis to pixel coordinates: lo -> pixel_lo, hi -> pixel_hi (either
// order, so image rows can grow downwards), linear or in log10 of the value.
struct AxisMap {
  double lo = 0.0;  // data (printed units)
  double hi = 1.0;
  AxisScale scale = AxisScale::kLinear;
  double pixel_lo = 0.0;
  double pixel_hi = 1.0;

  // Pixel coordinate of data value `value` (printed units); values outside extrapolate. On a
  // log axis a value <= 0 maps to -infinity.
  double ToPixel(double value) const;
  // The inverse.
  double FromPixel(double pixel) const;
};

// The printed range of an axis over data `values` (SI): Axis::min/max when given (converted),
// otherwise the data range widened to the enclosing ticks (linear: a multiple of the tick step;
// log: powers of ten). Non-finite values, and on a log axis values <= 0, are ignored. A range
// with no data is [0, 1] (linear) or [1, 10] (log); a single value is widened by one unit step.
struct PrintedRange {
  double lo = 0.0;
  double hi = 1.0;
};
PrintedRange ChooseRange(const Axis& axis, const std::vector<double>& values, int target_ticks);

}  // namespace valvemap::plot

#include "plot/axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace valvemap::plot {
namespace {

// Relative slack when deciding whether a tick lies inside a range (floating-point steps).
constexpr double kTickSlack = 1e-9;

std::string FormatG(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

double Log10Floor(double value) { return std::floor(std::log10(value) + kTickSlack); }

}  // namespace

std::string Axis::Label() const { return name + " [" + unit + "]"; }

double NiceNumber(double value, bool round) {
  const double exponent = std::floor(std::log10(value));
  const double power = std::pow(10.0, exponent);
  const double fraction = value / power;  // in [1, 10)
  double nice = 10.0;
  if (round) {
    if (fraction < 1.5)
      nice = 1.0;
    else if (fraction < 3.0)
      nice = 2.0;
    else if (fraction < 7.0)
      nice = 5.0;
  } else {
    if (fraction <= 1.0)
      nice = 1.0;
    else if (fraction <= 2.0)
      nice = 2.0;
    else if (fraction <= 5.0)
      nice = 5.0;
  }
  return nice * power;
}

double LinearTickStep(double lo, double hi, int target_count) {
  const double span = NiceNumber(hi - lo, false);
  return NiceNumber(span / std::max(1, target_count - 1), true);
}

std::vector<double> LinearTicks(double lo, double hi, int target_count) {
  const double step = LinearTickStep(lo, hi, target_count);
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - kTickSlack);
  const double last = std::floor(hi / step + kTickSlack);
  // step = mantissa * 10^exponent; k * mantissa is an exact integer, and dividing it by an exact
  // power of ten rounds once, so 3 * 0.2 gives 0.6, not 0.6000000000000001.
  const double exponent = Log10Floor(step);
  const double mantissa = std::round(step / std::pow(10.0, exponent));
  for (double k = first; k <= last; k += 1.0) {
    const double value =
        exponent < 0 ? k * mantissa / std::pow(10.0, -exponent) : k * mantissa * std::pow(10.0, exponent);
    ticks.push_back(value == 0.0 ? 0.0 : value);
  }
  return ticks;
}

std::vector<double> LogTicks(double lo, double hi) {
  const double first = std::ceil(std::log10(lo) - kTickSlack);
  const double last = Log10Floor(hi);
  std::vector<double> ticks;
  for (double e = first; e <= last; e += 1.0) ticks.push_back(std::pow(10.0, e));
  if (ticks.size() >= 3) return ticks;
  ticks.clear();
  for (double e = Log10Floor(lo); e <= last; e += 1.0) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      const double value = mantissa * std::pow(10.0, e);
      if (value >= lo * (1 - kTickSlack) && value <= hi * (1 + kTickSlack)) ticks.push_back(value);
    }
  }
  return ticks;
}

std::vector<std::string> TickLabels(const std::vector<double>& ticks, AxisScale scale) {
  std::vector<std::string> labels;
  double largest = 0.0;
  for (const double tick : ticks) largest = std::max(largest, std::abs(tick));
  const double step = ticks.size() >= 2 ? std::abs(ticks[1] - ticks[0]) : 1.0;
  const bool fixed = scale == AxisScale::kLinear && step >= 1e-3 && largest < 1e5;
  const int decimals = fixed ? std::max(0, static_cast<int>(-Log10Floor(step))) : 0;
  for (const double tick : ticks) {
    const double value = tick == 0.0 ? 0.0 : tick;  // no "-0"
    if (fixed) {
      char text[32];
      std::snprintf(text, sizeof text, "%.*f", decimals, value);
      labels.emplace_back(text);
    } else {
      labels.push_back(FormatG(value));
    }
  }
  return labels;
}

double AxisMap::ToPixel(double value) const {
  if (scale == AxisScale::kLog) {
    if (value <= 0.0) return -std::numeric_limits<double>::infinity();
    const double t = (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return pixel_lo + t * (pixel_hi - pixel_lo);
  }
  return pixel_lo + (value - lo) / (hi - lo) * (pixel_hi - pixel_lo);
}

double AxisMap::FromPixel(double pixel) const {
  const double t = (pixel - pixel_lo) / (pixel_hi - pixel_lo);
  if (scale == AxisScale::kLog) {
    return std::pow(10.0, std::log10(lo) + t * (std::log10(hi) - std::log10(lo)));
  }
  return lo + t * (hi - lo);
}

PrintedRange ChooseRange(const Axis& axis, const std::vector<double>& values, int target_ticks) {
  const bool log = axis.scale == AxisScale::kLog;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double si : values) {
    const double value = si * axis.unit_per_si;
    if (!std::isfinite(value) || (log && value <= 0.0)) continue;
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
  if (!(lo <= hi)) {
    lo = log ? 1.0 : 0.0;
    hi = log ? 10.0 : 1.0;
  } else if (lo == hi) {
    const double unit = lo == 0.0 ? 1.0 : std::pow(10.0, Log10Floor(std::abs(lo)));
    lo = log ? lo / 10.0 : lo - unit;
    hi = log ? hi * 10.0 : hi + unit;
  } else if (log) {
    lo = std::pow(10.0, Log10Floor(lo));
    hi = std::pow(10.0, std::ceil(std::log10(hi) - kTickSlack));
  } else {
    const double step = LinearTickStep(lo, hi, target_ticks);
    lo = std::floor(lo / step + kTickSlack) * step;
    hi = std::ceil(hi / step - kTickSlack) * step;
  }
  if (axis.min) lo = *axis.min * axis.unit_per_si;
  if (axis.max) hi = *axis.max * axis.unit_per_si;
  return PrintedRange{lo, hi};
}

}  // namespace valvemap::plot

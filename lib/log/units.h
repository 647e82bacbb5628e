// Units as rigs write them, and their conversion to SI. SI is the only unit system inside
// valvemap (ARCHITECTURE.md); this file and the printers are the only places that convert.
#pragma once

#include <string>
#include <string_view>

#include "base/error.h"

namespace valvemap {

// Physical quantity a unit measures. Angular velocity is its own quantity (rad/s vs m/s).
enum class Quantity {
  kDimensionless,
  kTime,             // s
  kLength,           // m
  kPressure,         // Pa
  kFlow,             // m^3/s
  kVoltage,          // V
  kCurrent,          // A
  kTemperature,      // degC (see SiUnitName)
  kAngle,            // rad
  kVelocity,         // m/s
  kAngularVelocity,  // rad/s
  kArea,             // m^2 (piston areas in recording metadata)
};

// Name of the SI unit valvemap uses inside for `quantity` ("Pa", "m^3/s", "degC", ...).
// Temperatures are held in degrees Celsius, an SI derived unit: the thesis's temperature law
// (eq 2.28) is written in degC, so holding K would put a conversion inside the model.
std::string_view SiUnitName(Quantity quantity);
std::string_view ToString(Quantity quantity);

// An affine map from a written unit to the internal unit: si = value * scale + offset.
struct Unit {
  std::string symbol;  // as written, e.g. "psi", "L/min", "°C"
  Quantity quantity = Quantity::kDimensionless;
  double scale = 1.0;
  double offset = 0.0;

  double ToSi(double value) const { return value * scale + offset; }
  double FromSi(double si) const { return (si - offset) / scale; }
};

// Parses a unit symbol (case as listed; surrounding spaces ignored):
//   time s, ms; length m, mm, um, µm, in; pressure Pa, kPa, MPa, bar, psi;
//   flow m^3/s, m3/s, L/min, l/min, lpm, gpm (US); voltage V, mV; current A, mA;
//   temperature degC, °C, C, K, degF, °F; angle rad, deg, °; velocity m/s, mm/s;
//   angular velocity rad/s, deg/s; area m^2, cm^2, mm^2, in^2; dimensionless "1" or "-".
// Unknown symbol -> kBadInput error `unknown unit "furlong" (known: s, ms, ...)` (callers add
// file:line:column).
Expected<Unit> ParseUnit(std::string_view symbol);

// The internal unit of `quantity` (scale 1, offset 0), e.g. what a column with no unit is read in.
Unit SiUnit(Quantity quantity);

}  // namespace valvemap

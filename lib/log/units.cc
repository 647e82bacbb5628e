#include "log/units.h"

#include <array>
#include <numbers>

#include "log/text.h"

namespace valvemap {
namespace {

// Exact definitions: 1 in = 0.0254 m; 1 lbf = 0.45359237 kg * 9.80665 m/s^2 (so 1 psi =
// 6894.757293168... Pa); 1 US gal = 231 in^3 = 3.785411784e-3 m^3; 1 L = 1e-3 m^3.
constexpr double kInch_m = 0.0254;
constexpr double kPsi_Pa = 0.45359237 * 9.80665 / (kInch_m * kInch_m);
constexpr double kLitre_m3 = 1e-3;
constexpr double kUsGallon_m3 = 231.0 * kInch_m * kInch_m * kInch_m;
constexpr double kMinute_s = 60.0;
constexpr double kDegree_rad = std::numbers::pi / 180.0;
constexpr double kKelvinOffset_degC = -273.15;  // degC = K - 273.15
constexpr double kFahrenheitScale = 5.0 / 9.0;  // degC = (degF - 32) * 5/9

struct UnitDefinition {
  std::string_view symbol;
  Quantity quantity;
  double scale;
  double offset;
};

constexpr std::array kUnits{
    UnitDefinition{"s", Quantity::kTime, 1.0, 0.0},
    UnitDefinition{"ms", Quantity::kTime, 1e-3, 0.0},
    UnitDefinition{"m", Quantity::kLength, 1.0, 0.0},
    UnitDefinition{"mm", Quantity::kLength, 1e-3, 0.0},
    UnitDefinition{"um", Quantity::kLength, 1e-6, 0.0},
    UnitDefinition{"µm", Quantity::kLength, 1e-6, 0.0},
    UnitDefinition{"in", Quantity::kLength, kInch_m, 0.0},
    UnitDefinition{"Pa", Quantity::kPressure, 1.0, 0.0},
    UnitDefinition{"kPa", Quantity::kPressure, 1e3, 0.0},
    UnitDefinition{"MPa", Quantity::kPressure, 1e6, 0.0},
    UnitDefinition{"bar", Quantity::kPressure, 1e5, 0.0},
    UnitDefinition{"psi", Quantity::kPressure, kPsi_Pa, 0.0},
    UnitDefinition{"m^3/s", Quantity::kFlow, 1.0, 0.0},
    UnitDefinition{"m3/s", Quantity::kFlow, 1.0, 0.0},
    UnitDefinition{"L/min", Quantity::kFlow, kLitre_m3 / kMinute_s, 0.0},
    UnitDefinition{"l/min", Quantity::kFlow, kLitre_m3 / kMinute_s, 0.0},
    UnitDefinition{"lpm", Quantity::kFlow, kLitre_m3 / kMinute_s, 0.0},
    UnitDefinition{"gpm", Quantity::kFlow, kUsGallon_m3 / kMinute_s, 0.0},
    UnitDefinition{"V", Quantity::kVoltage, 1.0, 0.0},
    UnitDefinition{"mV", Quantity::kVoltage, 1e-3, 0.0},
    UnitDefinition{"A", Quantity::kCurrent, 1.0, 0.0},
    UnitDefinition{"mA", Quantity::kCurrent, 1e-3, 0.0},
    UnitDefinition{"degC", Quantity::kTemperature, 1.0, 0.0},
    UnitDefinition{"°C", Quantity::kTemperature, 1.0, 0.0},
    UnitDefinition{"C", Quantity::kTemperature, 1.0, 0.0},
    UnitDefinition{"K", Quantity::kTemperature, 1.0, kKelvinOffset_degC},
    UnitDefinition{"degF", Quantity::kTemperature, kFahrenheitScale, -32.0 * kFahrenheitScale},
    UnitDefinition{"°F", Quantity::kTemperature, kFahrenheitScale, -32.0 * kFahrenheitScale},
    UnitDefinition{"rad", Quantity::kAngle, 1.0, 0.0},
    UnitDefinition{"deg", Quantity::kAngle, kDegree_rad, 0.0},
    UnitDefinition{"°", Quantity::kAngle, kDegree_rad, 0.0},
    UnitDefinition{"m/s", Quantity::kVelocity, 1.0, 0.0},
    UnitDefinition{"mm/s", Quantity::kVelocity, 1e-3, 0.0},
    UnitDefinition{"rad/s", Quantity::kAngularVelocity, 1.0, 0.0},
    UnitDefinition{"deg/s", Quantity::kAngularVelocity, kDegree_rad, 0.0},
    UnitDefinition{"m^2", Quantity::kArea, 1.0, 0.0},
    UnitDefinition{"cm^2", Quantity::kArea, 1e-4, 0.0},
    UnitDefinition{"mm^2", Quantity::kArea, 1e-6, 0.0},
    UnitDefinition{"in^2", Quantity::kArea, kInch_m* kInch_m, 0.0},
    UnitDefinition{"1", Quantity::kDimensionless, 1.0, 0.0},
    UnitDefinition{"-", Quantity::kDimensionless, 1.0, 0.0},
};

}  // namespace

std::string_view SiUnitName(Quantity quantity) {
  switch (quantity) {
    case Quantity::kDimensionless:
      return "1";
    case Quantity::kTime:
      return "s";
    case Quantity::kLength:
      return "m";
    case Quantity::kPressure:
      return "Pa";
    case Quantity::kFlow:
      return "m^3/s";
    case Quantity::kVoltage:
      return "V";
    case Quantity::kCurrent:
      return "A";
    case Quantity::kTemperature:
      return "degC";
    case Quantity::kAngle:
      return "rad";
    case Quantity::kVelocity:
      return "m/s";
    case Quantity::kAngularVelocity:
      return "rad/s";
    case Quantity::kArea:
      return "m^2";
  }
  return "1";
}

std::string_view ToString(Quantity quantity) {
  switch (quantity) {
    case Quantity::kDimensionless:
      return "dimensionless";
    case Quantity::kTime:
      return "time";
    case Quantity::kLength:
      return "length";
    case Quantity::kPressure:
      return "pressure";
    case Quantity::kFlow:
      return "flow";
    case Quantity::kVoltage:
      return "voltage";
    case Quantity::kCurrent:
      return "current";
    case Quantity::kTemperature:
      return "temperature";
    case Quantity::kAngle:
      return "angle";
    case Quantity::kVelocity:
      return "velocity";
    case Quantity::kAngularVelocity:
      return "angular velocity";
    case Quantity::kArea:
      return "area";
  }
  return "dimensionless";
}

Unit SiUnit(Quantity quantity) { return Unit{std::string(SiUnitName(quantity)), quantity, 1.0, 0.0}; }

Expected<Unit> ParseUnit(std::string_view symbol) {
  const std::string_view trimmed = TrimSpaces(symbol);
  for (const UnitDefinition& unit : kUnits) {
    if (unit.symbol == trimmed) {
      return Unit{std::string(unit.symbol), unit.quantity, unit.scale, unit.offset};
    }
  }
  std::string known;
  for (const UnitDefinition& unit : kUnits) {
    if (!known.empty()) known += ", ";
    known += unit.symbol;
  }
  return BadInput("unknown unit \"" + std::string(trimmed) + "\" (known: " + known + ")");
}

}  // namespace valvemap

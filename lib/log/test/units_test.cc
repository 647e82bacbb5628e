#include "log/units.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// Conversion factors are products of exact definitions; double arithmetic leaves at most a few
// ulp of rounding (1 ulp = 2.2e-16 relative).
constexpr double kConversionTolerance = 1e-15;

struct UnitCase {
  std::string symbol;
  Quantity quantity;
  double written;  // a value in `symbol`
  double si;       // the same value in the internal unit, from the unit's definition
};

// Every symbol ParseUnit documents, each with a value converted by hand from its definition.
const UnitCase kUnitCases[] = {
    {"s", Quantity::kTime, 2.5, 2.5},
    {"ms", Quantity::kTime, 2.5, 2.5e-3},
    {"m", Quantity::kLength, 0.5, 0.5},
    {"mm", Quantity::kLength, 1.5, 1.5e-3},
    {"um", Quantity::kLength, 12.0, 12e-6},
    {"µm", Quantity::kLength, 12.0, 12e-6},
    {"in", Quantity::kLength, 2.0, 0.0508},  // 1 in = 25.4 mm exactly
    {"Pa", Quantity::kPressure, 101325.0, 101325.0},
    {"kPa", Quantity::kPressure, 101.325, 101325.0},
    {"MPa", Quantity::kPressure, 21.0, 21e6},
    {"bar", Quantity::kPressure, 210.0, 21e6},
    {"psi", Quantity::kPressure, 1.0, 6894.757293168361},  // lbf / in^2
    {"m^3/s", Quantity::kFlow, 1e-3, 1e-3},
    {"m3/s", Quantity::kFlow, 1e-3, 1e-3},
    {"L/min", Quantity::kFlow, 60.0, 1e-3},  // 60 L/min = 1 L/s
    {"l/min", Quantity::kFlow, 60.0, 1e-3},
    {"lpm", Quantity::kFlow, 60.0, 1e-3},
    {"gpm", Quantity::kFlow, 60.0, 3.785411784e-3},  // US gallon = 3.785411784 L
    {"V", Quantity::kVoltage, 10.0, 10.0},
    {"mV", Quantity::kVoltage, 250.0, 0.25},
    {"A", Quantity::kCurrent, 0.02, 0.02},
    {"mA", Quantity::kCurrent, 20.0, 0.02},
    {"degC", Quantity::kTemperature, 40.0, 40.0},
    {"°C", Quantity::kTemperature, 40.0, 40.0},
    {"C", Quantity::kTemperature, 40.0, 40.0},
    {"K", Quantity::kTemperature, 313.15, 40.0},
    {"degF", Quantity::kTemperature, 104.0, 40.0},
    {"°F", Quantity::kTemperature, 104.0, 40.0},
    {"rad", Quantity::kAngle, 1.0, 1.0},
    {"deg", Quantity::kAngle, 180.0, std::numbers::pi},
    {"°", Quantity::kAngle, 90.0, std::numbers::pi / 2},
    {"m/s", Quantity::kVelocity, 0.2, 0.2},
    {"mm/s", Quantity::kVelocity, 200.0, 0.2},
    {"rad/s", Quantity::kAngularVelocity, 3.0, 3.0},
    {"deg/s", Quantity::kAngularVelocity, 360.0, 2 * std::numbers::pi},
    {"m^2", Quantity::kArea, 1.14e-3, 1.14e-3},
    {"cm^2", Quantity::kArea, 11.4, 1.14e-3},
    {"mm^2", Quantity::kArea, 1140.0, 1.14e-3},
    {"in^2", Quantity::kArea, 1.77, 1.77 * 0.0254 * 0.0254},  // 1 in^2 = 645.16 mm^2 exactly
    {"1", Quantity::kDimensionless, 0.7, 0.7},
    {"-", Quantity::kDimensionless, 0.7, 0.7},
};

TEST(ParseUnit, ConvertsEveryDocumentedUnitToSi) {
  for (const UnitCase& c : kUnitCases) {
    const Expected<Unit> unit = ParseUnit(c.symbol);
    ASSERT_TRUE(unit.has_value()) << c.symbol << ": " << unit.error().message;
    EXPECT_EQ(unit->symbol, c.symbol);
    EXPECT_EQ(unit->quantity, c.quantity) << c.symbol;
    EXPECT_TRUE(IsNearRelative(unit->ToSi(c.written), c.si, kConversionTolerance, c.symbol));
    EXPECT_TRUE(IsNearRelative(unit->FromSi(c.si), c.written, kConversionTolerance, c.symbol));
  }
}

TEST(ParseUnit, SupplyPressureOf650PsiIs4Point48MPa) {
  // The metadata example of the log-ingestion acceptance: 650 psi = 4.4816e6 Pa (to the 5 digits quoted there).
  constexpr double kQuotedDigits = 1e-5;
  const Expected<Unit> psi = ParseUnit("psi");
  ASSERT_TRUE(psi.has_value());
  EXPECT_TRUE(IsNearRelative(psi->ToSi(650.0), 4.4816e6, kQuotedDigits, "650 psi in Pa"));
}

TEST(ParseUnit, IgnoresSurroundingSpaces) {
  const Expected<Unit> unit = ParseUnit("  L/min ");
  ASSERT_TRUE(unit.has_value());
  EXPECT_EQ(unit->symbol, "L/min");
}

TEST(ParseUnit, UnknownUnitIsBadInputNamingIt) {
  const Expected<Unit> unit = ParseUnit("furlong");
  ASSERT_FALSE(unit.has_value());
  EXPECT_EQ(unit.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(unit.error().message,
            "unknown unit \"furlong\" (known: s, ms, m, mm, um, µm, in, Pa, kPa, MPa, bar, psi, "
            "m^3/s, m3/s, L/min, l/min, lpm, gpm, V, mV, A, mA, degC, °C, C, K, degF, °F, rad, "
            "deg, °, m/s, mm/s, rad/s, deg/s, m^2, cm^2, mm^2, in^2, 1, -)");
}

TEST(ParseUnit, IsCaseSensitiveWhereCaseChangesMeaning) {
  // "mA" is milliampere; "MA" is not a unit a rig writes and must not be read as one.
  EXPECT_FALSE(ParseUnit("MA").has_value());
  EXPECT_FALSE(ParseUnit("PSI").has_value());
}

TEST(SiUnitName, NamesTheInternalUnitOfEveryQuantity) {
  EXPECT_EQ(SiUnitName(Quantity::kTime), "s");
  EXPECT_EQ(SiUnitName(Quantity::kLength), "m");
  EXPECT_EQ(SiUnitName(Quantity::kPressure), "Pa");
  EXPECT_EQ(SiUnitName(Quantity::kFlow), "m^3/s");
  EXPECT_EQ(SiUnitName(Quantity::kVoltage), "V");
  EXPECT_EQ(SiUnitName(Quantity::kCurrent), "A");
  EXPECT_EQ(SiUnitName(Quantity::kTemperature), "degC");
  EXPECT_EQ(SiUnitName(Quantity::kAngle), "rad");
  EXPECT_EQ(SiUnitName(Quantity::kVelocity), "m/s");
  EXPECT_EQ(SiUnitName(Quantity::kAngularVelocity), "rad/s");
  EXPECT_EQ(SiUnitName(Quantity::kArea), "m^2");
  EXPECT_EQ(SiUnitName(Quantity::kDimensionless), "1");
  // Every internal unit name parses back to itself with scale 1 and offset 0.
  for (const Quantity q : {Quantity::kTime, Quantity::kLength, Quantity::kPressure, Quantity::kFlow, Quantity::kVoltage,
                           Quantity::kCurrent, Quantity::kTemperature, Quantity::kAngle, Quantity::kVelocity,
                           Quantity::kAngularVelocity, Quantity::kArea, Quantity::kDimensionless}) {
    const Expected<Unit> unit = ParseUnit(SiUnitName(q));
    ASSERT_TRUE(unit.has_value()) << ToString(q);
    EXPECT_EQ(unit->quantity, q);
    EXPECT_EQ(unit->scale, 1.0);
    EXPECT_EQ(unit->offset, 0.0);
    EXPECT_EQ(SiUnit(q).symbol, SiUnitName(q));
  }
}

}  // namespace
}  // namespace valvemap

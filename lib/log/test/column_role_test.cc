#include "log/column_role.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace valvemap {
namespace {

// Every alias, with the role it must map to.
const std::vector<std::pair<std::string, Role>> kAliases = {
    {"t", Role::kTime},           {"time", Role::kTime},
    {"x", Role::kSpool},          {"xv", Role::kSpool},          {"x_v", Role::kSpool},
    {"spool", Role::kSpool},      {"lvdt", Role::kSpool},
    {"dp", Role::kPressureDrop},  {"delta_p", Role::kPressureDrop},
    {"p1", Role::kPressureA},     {"pa", Role::kPressureA},      {"p_a", Role::kPressureA},
    {"p2", Role::kPressureB},     {"pb", Role::kPressureB},      {"p_b", Role::kPressureB},
    {"ps", Role::kSupply},        {"supply", Role::kSupply},
    {"pt", Role::kTank},          {"tank", Role::kTank},
    {"q", Role::kFlow},           {"flow", Role::kFlow},
    {"v", Role::kVoltage},        {"u", Role::kVoltage},         {"cmd", Role::kVoltage},
    {"voltage", Role::kVoltage},  {"input", Role::kVoltage},
    {"temp", Role::kTemperature}, {"T", Role::kTemperature},     {"temperature", Role::kTemperature},
    {"theta", Role::kAngle},      {"angle", Role::kAngle},
    {"cyl", Role::kCylinder},     {"cylinder", Role::kCylinder}, {"stroke", Role::kCylinder},
    {"actuator", Role::kCylinder}, {"piston", Role::kCylinder},  {"rod position", Role::kCylinder},
    {"theta_d", Role::kDesiredAngle}, {"desired angle", Role::kDesiredAngle}, {"theta_ref", Role::kDesiredAngle},
    {"x_cmd", Role::kSpoolCommand}, {"spool command", Role::kSpoolCommand}, {"x_d", Role::kSpoolCommand},
};

TEST(RoleFromAlias, MapsEveryAlias) {
  for (const auto& [alias, role] : kAliases) {
    EXPECT_EQ(RoleFromAlias(alias), role) << alias;
  }
}

TEST(RoleFromAlias, IgnoresCaseExceptForCapitalT) {
  for (const auto& [alias, role] : kAliases) {
    if (alias == "t" || alias == "T") continue;
    std::string upper = alias;
    for (char& c : upper) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    EXPECT_EQ(RoleFromAlias(upper), role) << upper;
  }
  EXPECT_EQ(RoleFromAlias("t"), Role::kTime);
  EXPECT_EQ(RoleFromAlias("T"), Role::kTemperature);
  EXPECT_EQ(RoleFromAlias("TIME"), Role::kTime);
}

TEST(RoleFromAlias, FoldsSpacesDashesAndUnderscores) {
  EXPECT_EQ(RoleFromAlias("Delta-P"), Role::kPressureDrop);
  EXPECT_EQ(RoleFromAlias("delta p"), Role::kPressureDrop);
  EXPECT_EQ(RoleFromAlias("X V"), Role::kSpool);
  EXPECT_EQ(RoleFromAlias("p__a"), Role::kPressureA);
}

TEST(RoleFromAlias, UnknownNameHasNoRole) {
  EXPECT_EQ(RoleFromAlias("pressure"), std::nullopt);
  EXPECT_EQ(RoleFromAlias("xx"), std::nullopt);
  EXPECT_EQ(RoleFromAlias(""), std::nullopt);
}

TEST(Role, NamesRoundTripAndQuantitiesMatchTheRoles) {
  const std::vector<std::pair<std::string, Quantity>> expected = {
      {"t", Quantity::kTime},         {"x", Quantity::kLength},    {"dp", Quantity::kPressure},
      {"p1", Quantity::kPressure},    {"p2", Quantity::kPressure}, {"ps", Quantity::kPressure},
      {"pt", Quantity::kPressure},    {"q", Quantity::kFlow},      {"v", Quantity::kVoltage},
      {"temp", Quantity::kTemperature}, {"theta", Quantity::kAngle},
      {"cyl", Quantity::kLength},     {"theta_d", Quantity::kAngle}, {"x_cmd", Quantity::kLength}};
  ASSERT_EQ(AllRoles().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Role role = AllRoles()[i];
    EXPECT_EQ(ToString(role), expected[i].first);
    EXPECT_EQ(RoleFromString(expected[i].first), role);
    EXPECT_EQ(RoleQuantity(role), expected[i].second) << expected[i].first;
  }
  EXPECT_EQ(RoleFromString("X"), std::nullopt);  // role names are exact, unlike aliases
}

}  // namespace
}  // namespace valvemap

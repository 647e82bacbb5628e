#include "log/column_role.h"

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace valvemap {
namespace {

// Every alias, with the role it must map to.
const std::vector<std::pair<std::string, Role>> kAliases = {
    {"t", Role::kTime},
    {"time", Role::kTime},
    {"x", Role::kSpool},
    {"xv", Role::kSpool},
    {"x_v", Role::kSpool},
    {"spool", Role::kSpool},
    {"lvdt", Role::kSpool},
    {"dp", Role::kPressureDrop},
    {"delta_p", Role::kPressureDrop},
    {"p1", Role::kPressureA},
    {"pa", Role::kPressureA},
    {"p_a", Role::kPressureA},
    {"p2", Role::kPressureB},
    {"pb", Role::kPressureB},
    {"p_b", Role::kPressureB},
    {"ps", Role::kSupply},
    {"supply", Role::kSupply},
    {"pt", Role::kTank},
    {"tank", Role::kTank},
    {"q", Role::kFlow},
    {"flow", Role::kFlow},
    {"v", Role::kVoltage},
    {"u", Role::kVoltage},
    {"cmd", Role::kVoltage},
    {"voltage", Role::kVoltage},
    {"input", Role::kVoltage},
    {"temp", Role::kTemperature},
    {"T", Role::kTemperature},
    {"temperature", Role::kTemperature},
    {"theta", Role::kAngle},
    {"angle", Role::kAngle},
    {"cyl", Role::kCylinder},
    {"cylinder", Role::kCylinder},
    {"stroke", Role::kCylinder},
    {"actuator", Role::kCylinder},
    {"piston", Role::kCylinder},
    {"rod position", Role::kCylinder},
    {"theta_d", Role::kDesiredAngle},
    {"desired angle", Role::kDesiredAngle},
    {"theta_ref", Role::kDesiredAngle},
    {"x_cmd", Role::kSpoolCommand},
    {"spool command", Role::kSpoolCommand},
    {"x_d", Role::kSpoolCommand},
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

// MatchRoles: headers written by rig software other than valvesim, each with the one role it
// must name and how (RoleMatch::Describe), with no --column flag.
struct HeaderExample {
  std::string header;
  Role role;
  std::string matched;
};

void PrintTo(const HeaderExample& example, std::ostream* out) { *out << '"' << example.header << '"'; }

class MatchRolesOnRealHeaders : public ::testing::TestWithParam<HeaderExample> {};

TEST_P(MatchRolesOnRealHeaders, NamesExactlyItsRole) {
  const HeaderExample& example = GetParam();
  const std::vector<RoleMatch> matches = MatchRoles(example.header);
  ASSERT_EQ(matches.size(), 1u) << example.header;
  EXPECT_EQ(matches[0].role, example.role) << example.header;
  EXPECT_EQ(matches[0].Describe(), example.matched) << example.header;
}

// One instance per header: spool, supply, oil temperature, port A, flow and cylinder, as
// bench software writes them (docs/log-ingestion.md).
INSTANTIATE_TEST_SUITE_P(
    Examples, MatchRolesOnRealHeaders,
    ::testing::Values(HeaderExample{"LVDT spool", Role::kSpool, "words \"lvdt\", \"spool\""},
                      HeaderExample{"Spool Pos.", Role::kSpool, "word \"spool\""},
                      HeaderExample{"x_spool", Role::kSpool, "words \"x\", \"spool\""},
                      HeaderExample{"p_supply", Role::kSupply, "words \"p\", \"supply\""},
                      HeaderExample{"Supply pressure", Role::kSupply, "words \"supply\", \"pressure\""},
                      HeaderExample{"T_oil", Role::kTemperature, "words \"t\", \"oil\""},
                      HeaderExample{"Oil temp", Role::kTemperature, "words \"oil\", \"temp\""},
                      HeaderExample{"Oil temperature", Role::kTemperature, "words \"oil\", \"temperature\""},
                      HeaderExample{"Pressure A", Role::kPressureA, "words \"pressure\", \"a\""},
                      HeaderExample{"P_A", Role::kPressureA, "alias \"P_A\""},
                      HeaderExample{"Flow rate", Role::kFlow, "word \"flow\""},
                      HeaderExample{"Cyl LVDT", Role::kCylinder, "words \"cyl\", \"lvdt\""}),
    [](const ::testing::TestParamInfo<HeaderExample>& example) {
      std::string name;
      for (const char c : example.param.header) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(MatchRoles, WholeHeaderAliasesKeepTheirRole) {
  for (const auto& [alias, role] : kAliases) {
    const std::vector<RoleMatch> matches = MatchRoles(alias);
    ASSERT_EQ(matches.size(), 1u) << alias;
    EXPECT_EQ(matches[0].role, role) << alias;
    EXPECT_TRUE(matches[0].alias) << alias;
  }
}

TEST(MatchRoles, MoreRigHeadersReadByTheirWords) {
  const std::vector<std::pair<std::string, Role>> headers = {{"Pressure B", Role::kPressureB},
                                                             {"P 2", Role::kPressureB},
                                                             {"Port A pressure", Role::kPressureA},
                                                             {"Pump pressure", Role::kSupply},
                                                             {"p_t", Role::kTank},
                                                             {"Return pressure", Role::kTank},
                                                             {"Differential pressure", Role::kPressureDrop},
                                                             {"Pressure drop", Role::kPressureDrop},
                                                             {"Valve command", Role::kVoltage},
                                                             {"u_cmd", Role::kVoltage},
                                                             {"Arm angle", Role::kAngle},
                                                             {"RVDT", Role::kAngle},
                                                             {"x_cyl", Role::kCylinder},
                                                             {"Piston pos", Role::kCylinder},
                                                             {"Time", Role::kTime},
                                                             {"Spool-Position", Role::kSpool},
                                                             {"Flow meter", Role::kFlow},
                                                             {"fluid.temperature", Role::kTemperature}};
  for (const auto& [header, role] : headers) {
    const std::vector<RoleMatch> matches = MatchRoles(header);
    ASSERT_EQ(matches.size(), 1u) << header;
    EXPECT_EQ(matches[0].role, role) << header;
  }
}

TEST(MatchRoles, HeadersWithAWordOfNoRuleNameNothing) {
  // The simulator's truth and pilot columns (valvesim, data/README.md) and headers that say
  // too little: none may be guessed at.
  for (const std::string header :
       {"q_true", "x_true", "dp_true", "p1_true", "p2_true", "q_valve_true", "dp_pilot", "dp_pilot_true",
        "Oil pressure", "pressure", "Pilot pressure", "Spool velocity", "Position", "a", "Tank level", ""}) {
    EXPECT_TRUE(MatchRoles(header).empty()) << header;
  }
}

TEST(MatchRoles, HeaderNamingTwoRolesGivesBoth) {
  const std::vector<RoleMatch> matches = MatchRoles("Supply pressure A");
  ASSERT_EQ(matches.size(), 2u);
  EXPECT_EQ(matches[0].role, Role::kPressureA);
  EXPECT_EQ(matches[0].Describe(), "words \"pressure\", \"a\"");
  EXPECT_EQ(matches[1].role, Role::kSupply);
  EXPECT_EQ(matches[1].Describe(), "words \"supply\", \"pressure\"");
  // A spool word beside a cylinder word: the sensor words yield, "spool" does not.
  const std::vector<RoleMatch> both = MatchRoles("Spool cylinder position");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].role, Role::kSpool);
  EXPECT_EQ(both[1].role, Role::kCylinder);
}

TEST(Role, NamesRoundTripAndQuantitiesMatchTheRoles) {
  const std::vector<std::pair<std::string, Quantity>> expected = {
      {"t", Quantity::kTime},           {"x", Quantity::kLength},    {"dp", Quantity::kPressure},
      {"p1", Quantity::kPressure},      {"p2", Quantity::kPressure}, {"ps", Quantity::kPressure},
      {"pt", Quantity::kPressure},      {"q", Quantity::kFlow},      {"v", Quantity::kVoltage},
      {"temp", Quantity::kTemperature}, {"theta", Quantity::kAngle}, {"cyl", Quantity::kLength},
      {"theta_d", Quantity::kAngle},    {"x_cmd", Quantity::kLength}};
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

#include "log/column_role.h"

#include <algorithm>
#include <array>
#include <string>

#include "log/text.h"

namespace valvemap {
namespace {

struct RoleDefinition {
  Role role;
  std::string_view name;
  Quantity quantity;
  // Lower-case aliases, compared with the normalised column name (see NormaliseKey in log/text.h).
  std::array<std::string_view, 6> aliases;
};

constexpr std::array kRoles{
    RoleDefinition{Role::kTime, "t", Quantity::kTime, {"t", "time"}},
    RoleDefinition{Role::kSpool, "x", Quantity::kLength, {"x", "xv", "x_v", "spool", "lvdt"}},
    RoleDefinition{Role::kPressureDrop, "dp", Quantity::kPressure, {"dp", "delta_p"}},
    RoleDefinition{Role::kPressureA, "p1", Quantity::kPressure, {"p1", "pa", "p_a"}},
    RoleDefinition{Role::kPressureB, "p2", Quantity::kPressure, {"p2", "pb", "p_b"}},
    RoleDefinition{Role::kSupply, "ps", Quantity::kPressure, {"ps", "supply"}},
    RoleDefinition{Role::kTank, "pt", Quantity::kPressure, {"pt", "tank"}},
    RoleDefinition{Role::kFlow, "q", Quantity::kFlow, {"q", "flow"}},
    RoleDefinition{Role::kVoltage, "v", Quantity::kVoltage, {"v", "u", "cmd", "voltage", "input"}},
    RoleDefinition{Role::kTemperature, "temp", Quantity::kTemperature, {"temp", "temperature"}},
    RoleDefinition{Role::kAngle, "theta", Quantity::kAngle, {"theta", "angle"}},
    RoleDefinition{Role::kCylinder, "cyl", Quantity::kLength,
                   {"cyl", "cylinder", "stroke", "actuator", "piston", "rod_position"}},
    RoleDefinition{Role::kDesiredAngle, "theta_d", Quantity::kAngle, {"theta_d", "desired_angle", "theta_ref"}},
    RoleDefinition{Role::kSpoolCommand, "x_cmd", Quantity::kLength, {"x_cmd", "spool_command", "x_d"}},
};

const RoleDefinition& Definition(Role role) {
  const auto found = std::find_if(kRoles.begin(), kRoles.end(),
                                  [role](const RoleDefinition& d) { return d.role == role; });
  VALVEMAP_CHECK(found != kRoles.end());
  return *found;
}

}  // namespace

std::string_view ToString(Role role) { return Definition(role).name; }

std::optional<Role> RoleFromString(std::string_view name) {
  for (const RoleDefinition& definition : kRoles) {
    if (definition.name == name) return definition.role;
  }
  return std::nullopt;
}

const std::vector<Role>& AllRoles() {
  static const std::vector<Role> roles = [] {
    std::vector<Role> all;
    for (const RoleDefinition& definition : kRoles) all.push_back(definition.role);
    return all;
  }();
  return roles;
}

Quantity RoleQuantity(Role role) { return Definition(role).quantity; }

std::optional<Role> RoleFromAlias(std::string_view column_name) {
  // The one case-sensitive alias: "t" is time and "T" temperature, as rigs and the thesis
  // write them; every other alias ignores case.
  if (column_name == "T") return Role::kTemperature;
  const std::string normalised = NormaliseKey(column_name);
  for (const RoleDefinition& definition : kRoles) {
    for (const std::string_view alias : definition.aliases) {
      if (!alias.empty() && alias == normalised) return definition.role;
    }
  }
  return std::nullopt;
}

}  // namespace valvemap

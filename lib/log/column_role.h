// What a column of a recording means to valvemap, independent of how the rig named it.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "log/units.h"

namespace valvemap {

enum class Role {
  kTime,          // t      [s]
  kSpool,         // x      [m]      main-stage spool position (LVDT)
  kPressureDrop,  // dp     [Pa]     across the metering edge (or primary-stage dP, see below)
  kPressureA,     // p1     [Pa]
  kPressureB,     // p2     [Pa]
  kSupply,        // ps     [Pa]
  kTank,          // pt     [Pa]
  kFlow,          // q      [m^3/s]
  kVoltage,       // v      [V]      command voltage
  kTemperature,   // temp   [degC]
  kAngle,         // theta  [rad]    arm angle (RVDT)
  kCylinder,      // cyl    [m]      actuator (cylinder) position, extension (cylinder LVDT)
  kDesiredAngle,  // theta_d [rad]   desired arm angle of a closed-loop run (Sec. 5.5)
  kSpoolCommand,  // x_cmd  [m]      spool position command of a spool-loop run (Sec. 2.3)
};

// The role names used on the command line and in JSON: t, x, dp, p1, p2, ps, pt, q, v, temp, theta, cyl,
// theta_d, x_cmd.
std::string_view ToString(Role role);
std::optional<Role> RoleFromString(std::string_view name);
const std::vector<Role>& AllRoles();

// The quantity a role's column must measure (Quantity::kPressure for dp, ...).
Quantity RoleQuantity(Role role);

// The role whose case-insensitive alias list contains `column_name` (the header without its
// unit), if any. Aliases: t/time; x/xv/x_v/spool/lvdt; dp/delta_p; p1/pa/p_a; p2/pb/p_b;
// ps/supply; pt/tank; q/flow; v/u/cmd/voltage/input; temp/T/temperature; theta/angle;
// cyl/cylinder/stroke/actuator/piston/rod position; theta_d/desired angle/theta_ref;
// x_cmd/spool command/x_d.
// The name is compared lower-cased with runs of ' ', '-', '_' folded to one '_' ("Delta-P" is
// delta_p, "X V" is x_v). The exception: "T" (capital, alone) is temperature while "t" is time.
std::optional<Role> RoleFromAlias(std::string_view column_name);

}  // namespace valvemap

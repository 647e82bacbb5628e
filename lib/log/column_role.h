// What a column of a recording means to valvemap, independent of how the rig named it.
#pragma once

#include <optional>
#include <string>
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

// How a header names a role: the whole header is an alias (RoleFromAlias), or some of its words
// do (MatchRoles).
struct RoleMatch {
  Role role;
  bool alias = false;  // the whole header is one of the role's aliases
  // The name as written when it is an alias; else the words that named the role (lower case,
  // in header order).
  std::vector<std::string> words;

  // `alias "P_A"`, `word "flow"` or `words "lvdt", "spool"`: what valvemap info prints.
  std::string Describe() const;
};

// Every role `column_name` (the header without its unit) names: none, one, or more than one
// (an ambiguous header, which the reader reports). A whole-header alias (RoleFromAlias) wins
// outright. Otherwise the name is split into words at ' ', '_', '-' and '.', lower-cased, and
// read with these rules (one rule fires per occurrence of its words):
//   t      time
//   x      spool, xv; also x, lvdt (the position sensor's names), unless a cylinder word is
//          there: "Cyl LVDT" is the cylinder's sensor
//   dp     dp; delta, differential or drop with p or pressure
//   p1/p2  p1, pa / p2, pb; p or pressure with a, 1 / b, 2     ("Pressure A", "P 2")
//   ps     ps, supply; p or pressure with s, supply or pump    ("p_supply", "Pump pressure")
//   pt     pt, tank; p or pressure with t, tank or return      ("Return pressure")
//   q      q, flow                                             ("Flow rate")
//   v      v, u, cmd, command, voltage, input                  ("Valve command")
//   temp   temp, temperature; t, temp or temperature with oil or fluid ("T_oil", "Oil temp")
//   theta  theta, angle, rvdt                                  ("Arm angle", "RVDT")
//   cyl    cyl, cylinder, stroke, actuator, piston, rod        ("Cyl LVDT", "Piston pos")
// The words pos, position, displacement, rate, meter, meas, measured, signal, port, valve and
// arm may stand beside them. A header with a word that is neither of these nor part of a rule
// that fired names no role: so "dp_pilot" (pilot), "x_true" (true; the simulator's truth
// columns) and "Oil pressure" (pressure, but of no port) are left alone, not guessed at.
std::vector<RoleMatch> MatchRoles(std::string_view column_name);

}  // namespace valvemap

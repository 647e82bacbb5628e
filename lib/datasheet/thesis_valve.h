// The published figures of the thesis's valve (Parker EHD31) that a datasheet can stand beside:
// one place each.
#pragma once

namespace valvemap::datasheet::thesis_valve {

// Primary stage: hysteresis under 2 % over its linear range of +-3 V (Sec. 2.2.1.5).
inline constexpr double kPrimaryHysteresisBound_pct = 2.0;
// The abrupt change of the flow gain between 1.2 and 1.4 mm of spool travel, where the
// notches hand over to the full edge (Sec. 3.2.3).
inline constexpr double kNotchToEdgeLow_m = 1.2e-3;
inline constexpr double kNotchToEdgeHigh_m = 1.4e-3;

}  // namespace valvemap::datasheet::thesis_valve

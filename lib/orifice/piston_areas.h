// The cylinder's piston areas for the flow from displacement (thesis Sec. 3.2.3: flow = piston
// area x velocity), from an option or from a recording's metadata:
//   blank (cap) side  --piston-area-m2 A, or "# piston_area_m2: A" (m^2, as valvesim writes it)
//                     or "# piston area: 1.77 in^2" (any area unit, log/units.h)
//   rod side          --rod-area-m2 A, or "# rod_area_m2: A" or "# rod area: A UNIT"
// An option wins over the metadata.
#pragma once

#include <optional>
#include <string>

#include "base/error.h"
#include "log/recording.h"

namespace valvemap {

// The cylinder side whose port a flow passes: the blank (cap) side at valve port A, the rod side
// (annulus) at port B (lib/sim/rig.h).
enum class CylinderSide { kBlank, kRod };

struct PistonAreaOptions {
  std::optional<double> piston_area_m2;  // blank side
  std::optional<double> rod_area_m2;     // rod side (annulus)
  // Usage error "--piston-area-m2: expected an area > 0 m^2, got -1" (or --rod-area-m2).
  Expected<void> Validate() const;
};

struct PistonAreas {
  double blank_m2 = 0.0;
  std::string blank_from;  // "--piston-area-m2" or "metadata"
  std::optional<double> rod_m2;
  std::string rod_from;  // empty without a rod area
};

// The areas for `recording`. kBadInput errors, exact texts:
//   "<file>: no piston area for the flow from displacement: give --piston-area-m2 A or the
//    metadata line '# piston_area_m2: A' (or '# piston area: A UNIT', any area unit)"
//   "<file>: metadata 'piston area': expected an area > 0 with an area unit (m^2, cm^2, mm^2,
//    in^2), got '1.77 psi'"
Expected<PistonAreas> ResolvePistonAreas(const Recording& recording, const PistonAreaOptions& options);

}  // namespace valvemap

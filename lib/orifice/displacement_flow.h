// Flow from the actuator's displacement (thesis Sec. 3.2.3): the cylinder LVDT differentiated
// (signal/velocity_estimate.h) times the piston area (orifice/piston_areas.h), in place of a
// flow meter. The flow is signed like the velocity: extension (the blank side filling) is
// positive, which keeps the valve map's convention (meter-in flow at x > 0 positive,
// orifice/flow_points.h). The area is that of the side whose port the flow passes: for one
// metering edge (fit --edge) its work port's side throughout (orifice/metering_edge.h
// WorkPortSide: the blank side for PA and AT, the rod side for PB and BT); without an edge the
// filling side's, the meter-in reading: the blank side's while extending, the rod side's while
// retracting (v < 0) when one is given, else the blank side's.
//
// The recording's flow role (q) moves to a derived column "q_displacement" with this flow, so
// the valve-map fit, the zone and the prediction read it as they read a meter, and the meter
// column, if any, is not used. Samples the velocity cannot be trusted at (signal/motion_margins.h:
// record ends, stops, stroke ends and reversals) get Q = 0, which every reader of the flow
// leaves out.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "log/recording.h"
#include "orifice/piston_areas.h"
#include "signal/velocity_estimate.h"

namespace valvemap {

inline constexpr const char* kDisplacementFlowColumn = "q_displacement";

struct DisplacementFlowOptions {
  PistonAreaOptions areas;
  std::optional<double> velocity_window_s;  // fixed window [s], else chosen from the data
  std::optional<CylinderSide> port_side;    // the edge's work-port side, else the filling side
  // Usage errors from the areas, or "--velocity-window-s: expected a window > 0 s, got 0".
  Expected<void> Validate() const;
};

// What the flow of one recording was made of, for the report and the model document.
struct DisplacementFlow {
  std::string file;
  std::string column;  // the cylinder position column's header
  PistonAreas areas;
  std::string no_motion;      // the position did not move: why (no flow, warned); else empty
  VelocityEstimate velocity;  // window, noise, lag (its samples are not kept here)
  std::size_t rows = 0;
  std::size_t kept = 0;            // samples with a flow
  std::size_t blank_side = 0;      // kept samples with the blank side's area
  std::size_t rod_side = 0;        // kept samples with the rod side's area
  std::size_t dropped_ends = 0;    // within half a window of the record's ends
  std::size_t dropped_events = 0;  // still, or within a window of a stop or reversal

  // "blank", "rod", "blank and rod" or "none": the areas the kept samples used.
  std::string side() const;
  // The larger area the kept samples used [m^2] (the blank side's when none was kept).
  double largest_area_m2() const;
  // The noise the window leaves in the flow [m^3/s]: the velocity noise x the larger area used.
  double flow_noise_m3_per_s() const;
};

// Replaces the flow of every recording (roles cyl and t needed) by the flow from displacement.
// A recording whose position does not move keeps no flow (a warning: a deadzone run, say) unless
// none moves, the error then. kBadInput errors, exact texts:
//   "<file>: expected a cylinder position column (role cyl) and a time column (role t) for the
//    flow from displacement"
//   "<file>:<line>:<col>: expected increasing time, got t = 1.2 s after t = 1.3 s"  (the t cell)
//   "<file>: column 'cyl [mm]': expected the position to move, it spans ... mm, within 10 x its
//    noise ... mm"
//   "<file>: column 'cyl [mm]': expected at least 25 samples for a 0.5 s velocity window, got 12"
//   "<file>: no rod-side area for the flow at port B from displacement: give --rod-area-m2 A or
//    the metadata line '# rod_area_m2: A' (or '# rod area: A UNIT', any area unit)"  (port_side
//    kRod)
//   and the area errors of orifice/piston_areas.h.
// One warning per recording gives the samples dropped and why.
Expected<std::vector<DisplacementFlow>> UseDisplacementFlow(std::vector<Recording>* recordings,
                                                            const DisplacementFlowOptions& options,
                                                            std::vector<std::string>* warnings);

}  // namespace valvemap

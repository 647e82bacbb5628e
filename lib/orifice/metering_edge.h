// The four metering edges of a four-way valve (thesis Sec. 5.3, Fig. 5.7) and how a recording
// gives one edge's operating points: which port pressures make its pressure drop, which spool
// sign opens it, and which way its flow runs. SI: pressures Pa, flows m^3/s.
//
//   edge  opens at  dP            flow
//   PA    x > 0     ps - p1       supply -> port A (meter-in of the blank side)
//   AT    x < 0     p1 - pt       port A -> tank   (meter-out of the blank side)
//   PB    x < 0     ps - p2       supply -> port B
//   BT    x > 0     p2 - pt       port B -> tank
// (lib/sim/spool_flow_law.h: the P->A and B->T edges open with s = x, P->B and A->T with s = -x.)
// A map of an edge is fitted in |x| with the edge's flow positive. The flow column is read at
// the edge's work port (A for PA and AT, B for PB and BT): a signed meter there reads the
// meter-out edges' flow (AT, BT) negative, a magnitude meter positive; both are accepted.
#pragma once

#include <cstddef>
#include <string>

#include "base/error.h"
#include "log/recording.h"
#include "orifice/modified_orifice.h"
#include "orifice/piston_areas.h"

namespace valvemap {

enum class MeteringEdge { kPA, kAT, kPB, kBT };

// "PA" | "AT" | "PB" | "BT" and back; FromString is a kUsage error otherwise.
std::string ToString(MeteringEdge edge);
Expected<MeteringEdge> MeteringEdgeFromString(const std::string& text);

// "P->A", "A->T", ...
std::string FlowPath(MeteringEdge edge);
// "ps - p1", "p1 - pt", ...
std::string PressureDropFormula(MeteringEdge edge);
// The spool side that opens the edge: kPositive (PA, BT) or kNegative (AT, PB).
OrificeBranch OpeningBranch(MeteringEdge edge);
// The cylinder side at the edge's work port: kBlank for PA and AT (port A: the flow is the blank
// side filling or emptying), kRod for PB and BT (port B). The flow from displacement uses that
// side's area whichever way the cylinder moves (orifice/displacement_flow.h).
CylinderSide WorkPortSide(MeteringEdge edge);

// What SelectMeteringEdge did to the flow column.
struct EdgeFlowSign {
  bool negated = false;          // the edge's flow read negative (a signed meter): taken as -q
  std::size_t against_edge = 0;  // readings of the minority sign with the edge open, set to 0
};

// Makes `recording` give the edge's operating points to AppendFlowPoints with
// branch = OpeningBranch(edge): the role dp becomes the edge's drop (a derived column
// "dp_AT = p1 - pt", located at the high-side pressure's cells; a recorded dp column loses its
// role). On the edge's open side the flow's sign is that of most readings: negative (a signed
// meter on a meter-out edge) negates the column; readings of the other sign (meter spikes
// through zero, a reversed flow) are set to 0, so AppendFlowPoints drops them with the readings
// at or below the meter's resolution. kBadInput "file: --edge AT: expected columns for roles p1
// and pt (dP = p1 - pt across A->T), missing pt; headers found: ..." when a pressure is missing.
Expected<EdgeFlowSign> SelectMeteringEdge(MeteringEdge edge, Recording* recording);

}  // namespace valvemap

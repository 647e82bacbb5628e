// Where a fit's or a zone's flow came from, for the documents and the tables: the flow meter
// (role q) or the actuator's displacement (orifice/displacement_flow.h). Document field
// "flow_source", SI:
//   {"kind": "meter"}
//   {"kind": "displacement", "column", "area_m2", "rod_area_m2" (null without one), "side"
//    ("blank" | "rod" | "blank and rod" | "none"), "window_s" (the longest window used),
//    "lag_s" (0: centred windows), "flow_noise_m3_per_s" (the largest), "files": [{file,
//    column, area_m2, area_from, rod_area_m2, rod_area_from, side, window_s, window_samples,
//    window_automatic, position_noise_m, velocity_noise_m_per_s, velocity_bias_m_per_s,
//    flow_noise_m3_per_s, lag_s, rows, kept, dropped_ends, dropped_events, moved}]}
// area_m2 and rod_area_m2 at the top are null where the files differ (each file has its own).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orifice/displacement_flow.h"

namespace valvemap {

// `flows` empty: the meter.
nlohmann::ordered_json FlowSourceJson(const std::vector<DisplacementFlow>& flows);

// One line per file ("" for the meter): column, side and area, window (s and samples), the
// noise left in the flow, the lag.
std::string FlowSourceTable(const std::vector<DisplacementFlow>& flows);

}  // namespace valvemap

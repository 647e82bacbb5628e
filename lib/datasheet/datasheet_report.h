// The datasheet as people and programs read it: a text table (every number with its unit, the
// thesis's published value beside the simulated figure where there is one) and the
// "valvemap/datasheet/1" document. Document fields (SI, units in the names; a section is absent
// when its test was not given):
//   schema, rated {pressure_drop_Pa, command_V},
//   flow {valve_drop_Pa, rated_flow_m3_per_s, rated_flow_negative_m3_per_s,
//         flow_gain_positive_m3_per_s_V, flow_gain_negative_m3_per_s_V, linearity_pct,
//         symmetry_pct, hysteresis_V, hysteresis_pct, deadband_command_V, deadband_command_pct,
//         flow_edge_spool_m, pilot_hysteresis_V, pilot_hysteresis_pct_of_linear_range,
//         curve [{command_V, spool_m, flow_m3_per_s, direction}]},
//   pressure_gain {valve_drop_Pa, gain_Pa_per_m, gain_Pa_per_V, gain_pct_per_pct, overlap_m,
//         overlap_V, overlap_pct, null_spool_m, curve [{command_V, spool_m, load_pressure_Pa, direction}]},
//   threshold {threshold_V, threshold_pct, resolution_V, reversals, source},
//   leakage {valve_drop_Pa, null_leakage_m3_per_s, max_leakage_m3_per_s, max_leakage_command_V,
//         curve [{command_V, spool_m, leakage_m3_per_s, direction}]},
//   frequency_response {bandwidth_3db_hz, phase_90_hz, source},
//   thesis {primary_hysteresis_bound_pct, notch_to_edge_low_m, notch_to_edge_high_m},
//   provenance.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "datasheet/valve_datasheet.h"

namespace valvemap::datasheet {

// The document without provenance (the caller adds it).
nlohmann::ordered_json DatasheetToJson(const Datasheet& datasheet);

// The text table.
std::string DatasheetTable(const Datasheet& datasheet);

}  // namespace valvemap::datasheet

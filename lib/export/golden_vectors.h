// Golden vectors (valvemap export --golden FILE): inputs and the toolkit's own double-precision
// results that a target build of the runtime with the generated header must reproduce.
// Text, one record per line, numbers with round-trip precision (%.17g), '#' starts a comment:
//   flow     X_m DP_Pa Q_m3_per_s                    Q = ModifiedOrifice::Flow (eq 3.8)
//   inverse  Q_m3_per_s DP_Pa X_m                    root of eq 5.4, bisection in long double
//   meter_out_flow     X_m DP_Pa Q_m3_per_s          the same on the meter-out edge's map
//   meter_out_inverse  Q_m3_per_s DP_Pa X_m          (metering.meter_out, x = |x|)
//   zone     DP_Pa Q_m3_per_s INSIDE                 lib/zone PolygonsContain (or rectangle)
//   spool    reset                                   controller state back to rest
//   map_update LAMBDA BOUND P0 PMAX Q WINDOW_s TOL   the online update's settings (--adapt); the
//                                                    runtime must start from both edges' maps
//   spool    R_m X_m V_V XREF_m SCALE_V SCALE_m      one period of the spool controller
// A record's result matches when |runtime - expected| <= tolerance x scale, the scale being
// |expected| for flow and inverse and the operands' magnitude given on spool lines
// (lib/export/test/golden_check.c states the tolerances: 4 ulp in double, 256 in float).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "design/controller_document.h"
#include "export/runtime_parameters.h"
#include "orifice/modified_orifice.h"

namespace valvemap {

// `model` is the meter-in map (the header's map and metering.meter_in), `meter_out` the map
// exported as metering.meter_out (the same model when the meter-out edge reuses it).
std::string GoldenVectorsText(const ModifiedOrifice& model, const ModifiedOrifice& meter_out,
                              const RuntimeParameters& parameters, const std::optional<ExportZone>& zone,
                              const std::optional<ControllerParameters>& controller, const nlohmann::json& provenance);

}  // namespace valvemap

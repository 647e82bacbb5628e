// The fit's figures (`valvemap fit --plot DIR`), PNG via lib/plot:
//   DIR/fit_flow.png       measured points and fitted curves Q(dP) per spool position (thesis
//                          Fig. 3.18), the classical orifice baseline as thin lines
//   DIR/fit_residuals.png  relative residual Q_model/Q_measured - 1 [%] against dP, per position
#pragma once

#include <string>
#include <vector>

#include "base/error.h"
#include "orifice/flow_points.h"
#include "orifice/orifice_fit.h"

namespace valvemap {

// Writes both figures into `directory` (created if missing); returns the paths written.
// kBadInput when the folder cannot be created or written.
Expected<std::vector<std::string>> WriteFitFigures(const OrificeFit& fit, const FlowPoints& points,
                                                   const std::string& directory);

}  // namespace valvemap

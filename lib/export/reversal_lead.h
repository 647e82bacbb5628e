// How long before a reversal the feedforward controller sends the spool across the overlap
// (deadzone compensation, thesis future work 4; runtime/feedforward_controller.h
// reversal_lead_s).
#pragma once

#include "runtime/metering.h"

namespace valvemap {

// Half the time the spool needs at its slew rate to cross from one edge's opening start to the
// other's, x_in + x_out over 2 v: begun that long ahead, the crossing is centred on the
// reversal, so the spool passes null when the flow wanted changes sign. Each opening start is
// vm_spool_opening_start's at the middle of its map's data pressure drop (the meter-out one with
// its bias): for the bundled maps 1.31 mm each way, at 7.4 mm/s 0.18 s.
// 0 when neither edge has an overlap to cross (both maps pass flow from 0) or for a speed that is
// not positive.
double ReversalLead_s(const vm_metering& metering, double slew_rate_m_per_s);

}  // namespace valvemap

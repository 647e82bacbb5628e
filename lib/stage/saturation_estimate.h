// The two saturations a controller must respect (thesis Sec. 2.2.1.5 and 2.2.3.2), identified
// from tests that go past them:
//  - the primary stage's command saturation: dP follows the command linearly up to +-V_s and
//    is flat beyond (the ramps of Fig. 2.17 to +-5 V). From the part of each ramp moving away
//    from 0 V (on the way back the hysteresis play shifts the knee by 2 h), the fit
//      dP = c + K min(|V|, V_s)
//    with V_s found by profiling the sum of squares over the sampled |V| and its standard error
//    from the Gauss-Newton covariance of (c, K, V_s);
//  - the main stage's spool travel: a step large enough to drive the spool into its end stop
//    (about +-4 mm, Sec. 2.2.3.2) holds |x| there. A stop is told from a settled linear response
//    by the arrival: the spool reaches the held value at a good part of its peak speed, where an
//    exponential approach arrives at almost none. The limit is the mean held |x|, its standard
//    error the held samples' spread over sqrt(n).
// Neither is ever guessed: when the data do not reach the limit the value is absent and the note
// says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "stage/stage_record.h"

namespace valvemap {

struct SaturationEstimate {
  std::optional<double> value;           // V_s [V] or the travel limit [m]
  std::optional<double> standard_error;  // same unit
  std::string note;                      // why there is no value (empty when there is one)
};

// From ramp records (input command [V], output dP [Pa]). The knee counts only when the flat part
// is at least `min_flat_fraction` of the largest |V| reached. kBadInput when a ramp has fewer than
// 10 samples moving away from 0 V.
Expected<SaturationEstimate> EstimateCommandSaturation(const std::vector<StageRecord>& ramps,
                                                       double min_flat_fraction = 0.05);

// From step records (output spool position [m]); records whose spool does not arrive at an end
// stop are passed over.
SaturationEstimate EstimateSpoolTravel(const std::vector<StageRecord>& steps);

}  // namespace valvemap

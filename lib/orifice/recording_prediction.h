// `valvemap predict`: a valve map's flow for every row of a recording, and its %RSRE (eq 3.15)
// where the recording has a measured flow.
#pragma once

#include <cstddef>
#include <vector>

#include "base/error.h"
#include "log/recording.h"
#include "orifice/modified_orifice.h"

namespace valvemap {

struct RecordingPrediction {
  std::vector<double> q_model_m3_per_s;  // per row; 0 off the model's branch or at dP <= 0
  std::vector<double> rsre_pct;          // per row (empty without a q column); NaN where Q = 0
  std::size_t off_branch = 0;            // rows with x on the other side (or 0), or dP <= 0
  std::size_t outside_domain = 0;        // rows outside the model's fitted domain
  double mean_rsre_pct = 0.0;            // over rows with a finite %RSRE
  double max_rsre_pct = 0.0;
};

// Needs roles x and dp (kBadInput naming the file otherwise). Measured flows are compared by
// magnitude on the negative branch (a signed meter reads Q < 0 there).
Expected<RecordingPrediction> PredictRecording(const ModifiedOrifice& model, const Recording& recording);

}  // namespace valvemap

#include "stage/primary_stage.h"

#include "stage/thesis_parameters.h"

namespace valvemap {

TransferFunction PrimaryStageModel::TransferFunctionAt(double supply_Pa, double gain_factor) const {
  return {{GainAt(supply_Pa) * gain_factor}, {tau_s, 1.0}};
}

PrimaryStageModel ThesisPrimaryStage() {
  PrimaryStageModel model;
  model.slope_per_V = thesis::kPrimaryGainSlope_per_V;
  model.offset_Pa_per_V = thesis::kPrimaryGainOffset_Pa_per_V;
  model.tau_s = thesis::kPrimaryTimeConstant_s;
  model.linear_range_V = thesis::kPrimaryLinearRange_V;
  model.supply_min_Pa = thesis::kLowCornerSupply_Pa;
  model.supply_max_Pa = thesis::kHighCornerSupply_Pa;
  return model;
}

}  // namespace valvemap

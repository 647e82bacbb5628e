#include "stage/main_stage.h"

#include "stage/thesis_parameters.h"

namespace valvemap {

TransferFunction MainStageModel::PositionFromPressure() const {
  return {{pilot_area_m2}, {m_kg, beta_Ns_per_m, k_N_per_m}};
}

double MainStageModel::DominantPole_rad_s() const { return DominantPole(PositionFromPressure()).real(); }

MainStageModel ThesisMainStage() {
  MainStageModel model;
  model.m_kg = thesis::kSpoolMass_kg;
  model.beta_Ns_per_m = thesis::kEffectiveDamping_Ns_per_m;
  model.k_N_per_m = thesis::kSpringRate_N_per_m;
  model.pilot_area_m2 = thesis::kPilotArea_m2;
  model.temperature_factor = ThesisTemperatureFactor();
  return model;
}

}  // namespace valvemap

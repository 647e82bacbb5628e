#include "design/controller_document.h"

#include "base/json_document.h"
#include "stage/stage_documents.h"

namespace valvemap {
namespace {

nlohmann::ordered_json Corner(const CornerAnalysis& corner) {
  return {{"name", corner.name},
          {"numerator", corner.plant.numerator},
          {"denominator", corner.plant.denominator},
          {"spool_loop_poles_rad_s", PolesJson(corner.spool_loop_poles)},
          {"dominant_pole_rad_s", corner.dominant_pole_rad_s},
          {"settling_time_s", corner.settling_time_s},
          {"steady_state_ratio", corner.steady_state_ratio}};
}

}  // namespace

nlohmann::ordered_json ControllerBody(const ControllerDesign& design) {
  const ControllerDesignOptions& options = design.options;
  nlohmann::ordered_json body;
  body["loop_gain"] = design.loop_gain_V_per_m;
  body["loop_gain_source"] = design.loop_gain_given ? "given" : "pole";
  body["target_pole_rad_s"] = options.pole_rad_s;
  body["period_s"] = options.period_s;
  body["integrator"] = options.integrator;
  body["dominant_pole_rad_s"] = design.reference_loop_poles.front().real();
  body["settling_time_s"] = design.reference_loop_settling_time_s;
  body["reference_plant"] = {
      {"gain", design.reference_plant_gain},
      {"gain_source", design.reference_plant_gain_given ? "given" : "geometric mean of the corners"},
      {"numerator", design.reference_plant.numerator},
      {"denominator", design.reference_plant.denominator}};
  body["reference_loop"] = {{"numerator", design.reference_loop.numerator},
                            {"denominator", design.reference_loop.denominator},
                            {"poles_rad_s", PolesJson(design.reference_loop_poles)},
                            {"dc_gain", design.reference_loop.DcGain()},
                            {"dominant_pole_rad_s", design.reference_loop_poles.front().real()},
                            {"settling_time_s", design.reference_loop_settling_time_s}};
  body["reference_model"] = {{"numerator", design.reference_model.numerator},
                             {"denominator", design.reference_model.denominator},
                             {"poles_rad_s", PolesJson(design.reference_model_poles)},
                             {"dropped_pole_rad_s", design.dropped_pole.real()},
                             {"dc_gain", design.reference_model.DcGain()},
                             {"settling_time_s", design.reference_model_settling_time_s}};
  const DiscreteSystem& d = design.discrete;
  body["discrete"] = {{"period_s", options.period_s},
                      {"a", {{d.phi(0, 0), d.phi(0, 1)}, {d.phi(1, 0), d.phi(1, 1)}}},
                      {"b", {d.gamma_late(0), d.gamma_late(1)}},
                      {"c", {d.c(0), d.c(1)}},
                      {"realisation", "controllable canonical form (lib/stage/lti_simulation.cc)"}};
  body["spool_loop"] = {
      {"proportional_V_per_m", design.spool_gain_V_per_m},
      {"proportional_source", design.spool_gain_given ? "given" : "largest without overshoot at every corner"},
      {"integral_V_per_m_s", design.spool_integral_V_per_m_s},
      {"voltage_min_V", -options.voltage_limit_V},
      {"voltage_max_V", options.voltage_limit_V}};
  if (design.slew_rate_m_per_s) body["spool_loop"]["slew_rate_m_per_s"] = *design.slew_rate_m_per_s;
  body["corners"] = nlohmann::ordered_json::array();
  for (const CornerAnalysis& corner : design.corners) body["corners"].push_back(Corner(corner));
  return body;
}

}  // namespace valvemap

#include "kinematics/arm_fit_document.h"

#include "stage/stage_documents.h"

namespace valvemap {

std::string LinkOrderText(LongerLink longer) {
  return std::string(longer == LongerLink::kAc ? "l_AC" : "l_BC") +
         " taken as the longer link: eqs 4.11 and 4.21 are symmetric in l_BC and l_AC, so the recordings cannot "
         "tell which is which";
}

nlohmann::ordered_json ArmFitBody(const ArmFit& fit, const ArmFitOptions& options, const ArmAreas& areas) {
  nlohmann::ordered_json body;
  body["model"] =
      "cyl = l_AB(theta - angle_offset) - lvdt_zero (eqs 4.2, 4.11); l_AB' = theta' l_BC sin(alpha - theta*) "
      "(eqs 4.17-4.21)";
  nlohmann::ordered_json errors = nlohmann::ordered_json::object(), ci95 = nlohmann::ordered_json::object();
  nlohmann::ordered_json undetermined = nlohmann::ordered_json::array();
  for (const ArmParameterEstimate& p : fit.parameters) {
    body[p.name] = p.value;
    errors[p.name] = p.standard_error ? nlohmann::ordered_json(*p.standard_error) : nlohmann::ordered_json();
    ci95[p.name] = p.half_width_95 ? nlohmann::ordered_json({p.value - *p.half_width_95, p.value + *p.half_width_95})
                                   : nlohmann::ordered_json();
    if (!p.determined) undetermined.push_back(p.name);
  }
  body["standard_errors"] = errors;
  body["ci95"] = ci95;
  body["undetermined"] = undetermined;
  body["determined_fraction"] = options.determined_fraction;
  body["link_order"] = LinkOrderText(options.longer_link);
  body["weakest_combination"] = {{"direction", fit.weakest_combination},
                                 {"rms_change_rad", fit.weakest_rms_change_rad}};
  body["uncertainty"] = UncertaintyJson(fit.identifiability, fit.uncertainty);
  body["range_rad"] = {fit.theta_min_rad, fit.theta_max_rad};
  body["range_from"] = fit.range_from_recordings ? "recordings" : "--range-deg";
  body["piston_area_m2"] = areas.piston_area_m2;
  if (areas.rod_area_m2) body["rod_area_m2"] = *areas.rod_area_m2;
  body["piston_area_from"] = areas.from;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const ArmVelocityTrace& trace : fit.traces) {
    runs.push_back({{"file", trace.name},
                    {"samples", trace.measured_m_per_s.size()},
                    {"velocity_fit_pct", trace.quality.fit_pct}});
  }
  body["fit"] = {{"angle_rms_rad", fit.angle_rms_rad},          {"velocity_fit_pct", fit.velocity.fit_pct},
                 {"velocity_rms_m_per_s", fit.velocity.rms},    {"samples", fit.samples},
                 {"converged", fit.summary.IsSolutionUsable()}, {"runs", runs}};
  return body;
}

}  // namespace valvemap

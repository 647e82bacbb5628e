// The controller document, schema valvemap/controller/1, written by `sysid design` and read by
// `valvemap export`. Fields (SI, units in the names; polynomials in descending powers of s):
//   loop_gain                  P of the reference loop [V/m] (top level: what checks read)
//   loop_gain_source           "given" | "pole" (placed at target_pole_rad_s)
//   target_pole_rad_s, period_s, integrator
//   dominant_pole_rad_s, settling_time_s   of the full reference loop (thesis: -18.4, 0.218 s)
//   reference_plant            {gain, gain_source "given" | "geometric mean of the corners",
//                               numerator, denominator}             [m/V]
//   reference_loop             {numerator, denominator, poles_rad_s [[re, im]...], dc_gain,
//                               dominant_pole_rad_s, settling_time_s}
//   reference_model            {numerator, denominator, poles_rad_s, dropped_pole_rad_s,
//                               dc_gain, settling_time_s}  (reduced, eq 2.39 form)
//   discrete                   {period_s, a [[2x2]], b [2], c [2], realisation}: ZOH of the
//                               reference model, x_ref = c z, z+ = a z + b r
//   spool_loop                 {proportional_V_per_m, proportional_source "given" |
//                               "largest without overshoot at every corner",
//                               integral_V_per_m_s, voltage_min_V, voltage_max_V,
//                               slew_rate_m_per_s (optional: SpoolSlewRate_m_per_s)}
//   corners[]                  {name, numerator, denominator, spool_loop_poles_rad_s,
//                               dominant_pole_rad_s, settling_time_s, steady_state_ratio}:
//                               the whole controller, command -> spool, at that corner
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "design/controller_design.h"

namespace valvemap {

inline constexpr const char* kControllerKind = "controller";
inline constexpr int kControllerVersion = 1;

// The corner plants of a valvemap/valve-plant/1 document (`corners[]` with `name`,
// `numerator`, `denominator`). kBadInput "path: corners/i/field: expected ..." otherwise.
Expected<std::vector<DesignCorner>> ReadDesignCorners(const std::string& path);
// The same from a parsed valve-plant document (schema already checked: ParseDocument).
Expected<std::vector<DesignCorner>> DesignCornersFromDocument(const nlohmann::ordered_json& document,
                                                              const std::string& path);

// The spool's speed at the voltage limit from a valve-plant document's stage models [m/s]: the
// pilot force at full primary gain (K_T = 1: the temperature eq 2.17 was measured at, Sec.
// 2.2.2.1) over the main stage's damping, V_max K_p(Ps) A_p / beta* (eq 2.36 at rest: the mass,
// the primary lag and the spring, 3720 N/m x 1.3 mm = 5 N against ~130 N, neglected), at the
// lowest supply of its operating range, where the spool is slowest. nullopt when the document has
// no primary, main or operating_range (stage fits of another origin); kBadInput "path: field:
// expected ..." when they are malformed or give no positive speed.
Expected<std::optional<double>> SpoolSlewRate_m_per_s(const nlohmann::ordered_json& plant_document,
                                                      const std::string& path, double voltage_limit_V);

// The document's fields after schema and provenance.
nlohmann::ordered_json ControllerBody(const ControllerDesign& design);

// What the exported header carries from a controller document.
struct ControllerParameters {
  double period_s = 0.0;
  double a[2][2] = {};
  double b[2] = {};
  double c[2] = {};
  double proportional_V_per_m = 0.0;
  double integral_V_per_m_s = 0.0;
  double voltage_min_V = 0.0;
  double voltage_max_V = 0.0;
  std::optional<double> slew_rate_m_per_s;  // spool_loop/slew_rate_m_per_s, where the document has it
  std::vector<double> reference_numerator;
  std::vector<double> reference_denominator;
};

// Reads a valvemap/controller/1 document. kBadInput naming the file and the field otherwise.
Expected<ControllerParameters> ReadControllerParameters(const std::string& path);
// The same from a parsed controller document (schema already checked: ParseDocument).
Expected<ControllerParameters> ControllerParametersFromDocument(const nlohmann::ordered_json& document,
                                                                const std::string& path);

}  // namespace valvemap

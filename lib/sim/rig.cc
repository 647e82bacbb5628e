#include "sim/rig.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>
#include <vector>

#include "base/json_document.h"
#include "stage/thesis_parameters.h"

namespace valvemap::sim {
namespace {

constexpr char kRigKind[] = "rig";
constexpr int kRigVersion = 1;

constexpr double kDegree_rad = std::numbers::pi / 180.0;
// Spool travel limit (Sec. 2.2.3.2: saturation at about +-4 mm).
constexpr double kTravelLimit_m = 4e-3;
// Arm range of motion (Ch. 4): -18.5 deg <= theta <= 28.75 deg.
constexpr double kArmThetaMin_rad = -18.5 * kDegree_rad;
constexpr double kArmThetaMax_rad = 28.75 * kDegree_rad;
// Oil temperature of the primary-stage tests (Sec. 2.2.2.1, cooler set point): eq 2.17 was
// measured there, so K_T = 1 at this temperature.
constexpr double kPrimaryTestTemperature_degC = 38.0;
// Control period (Sec. 2.3).
constexpr double kControlPeriod_s = 1e-3;

enum class Range { kPositive, kNonNegative, kAny };

// One parameter: where it lives in the JSON document and in the struct.
template <typename Value>
struct Field {
  const char* section;
  const char* key;
  Value* value;
  Range range;
};

// The single table of every parameter, used to write, read and validate (no field is listed
// twice). `RigT` is Rig or const Rig.
template <typename RigT>
auto Fields(RigT& r) {
  using Value = std::conditional_t<std::is_const_v<RigT>, const double, double>;
  using F = Field<Value>;
  constexpr Range P = Range::kPositive, N = Range::kNonNegative, A = Range::kAny;
  return std::vector<F>{
      {"fluid", "density_kg_per_m3", &r.fluid.density_kg_per_m3, P},
      {"fluid", "viscosity_m2_per_s", &r.fluid.viscosity_m2_per_s, P},
      {"fluid", "reference_temperature_degC", &r.fluid.reference_temperature_degC, A},
      {"fluid", "viscosity_slope_per_degC", &r.fluid.viscosity_slope_per_degC, N},
      {"fluid", "bulk_modulus_Pa", &r.fluid.bulk_modulus_Pa, P},
      {"primary_stage", "gain_slope_per_V", &r.primary_stage.gain_slope_per_V, N},
      {"primary_stage", "gain_offset_Pa_per_V", &r.primary_stage.gain_offset_Pa_per_V, N},
      {"primary_stage", "time_constant_s", &r.primary_stage.time_constant_s, P},
      {"primary_stage", "saturation_V", &r.primary_stage.saturation_V, P},
      {"primary_stage", "hysteresis_half_width_V", &r.primary_stage.hysteresis_half_width_V, N},
      {"primary_stage", "temperature_c2_per_degC2", &r.primary_stage.temperature_c2_per_degC2, A},
      {"primary_stage", "temperature_c1_per_degC", &r.primary_stage.temperature_c1_per_degC, A},
      {"primary_stage", "temperature_c0", &r.primary_stage.temperature_c0, A},
      {"primary_stage", "full_gain_temperature_degC", &r.primary_stage.full_gain_temperature_degC, A},
      {"main_stage", "mass_kg", &r.main_stage.mass_kg, P},
      {"main_stage", "damping_Ns_per_m", &r.main_stage.damping_Ns_per_m, P},
      {"main_stage", "spring_N_per_m", &r.main_stage.spring_N_per_m, P},
      {"main_stage", "pilot_area_m2", &r.main_stage.pilot_area_m2, P},
      {"main_stage", "stiction_N", &r.main_stage.stiction_N, N},
      {"main_stage", "coulomb_N", &r.main_stage.coulomb_N, N},
      {"main_stage", "travel_limit_m", &r.main_stage.travel_limit_m, P},
      {"metering_edge", "overlap_m", &r.metering_edge.overlap_m, N},
      {"metering_edge", "notch_end_m", &r.metering_edge.notch_end_m, N},
      {"metering_edge", "notch_area_gradient_m", &r.metering_edge.notch_area_gradient_m, N},
      {"metering_edge", "full_area_gradient_m", &r.metering_edge.full_area_gradient_m, P},
      {"metering_edge", "discharge_coefficient", &r.metering_edge.discharge_coefficient, P},
      {"metering_edge", "critical_flow_number", &r.metering_edge.critical_flow_number, P},
      {"metering_edge", "radial_clearance_m", &r.metering_edge.radial_clearance_m, N},
      {"metering_edge", "spool_diameter_m", &r.metering_edge.spool_diameter_m, P},
      {"metering_edge", "min_seal_length_m", &r.metering_edge.min_seal_length_m, P},
      {"cylinder", "bore_m", &r.cylinder.bore_m, P},
      {"cylinder", "rod_m", &r.cylinder.rod_m, P},
      {"cylinder", "dead_volume_m3", &r.cylinder.dead_volume_m3, P},
      {"cylinder", "viscous_Ns_per_m", &r.cylinder.viscous_Ns_per_m, N},
      {"cylinder", "coulomb_N", &r.cylinder.coulomb_N, N},
      {"cylinder", "coulomb_velocity_m_per_s", &r.cylinder.coulomb_velocity_m_per_s, P},
      {"arm", "l_ca_m", &r.arm.geometry.l_ca_m, P},
      {"arm", "l_dc_m", &r.arm.geometry.l_dc_m, P},
      {"arm", "l_bd_m", &r.arm.geometry.l_bd_m, P},
      {"arm", "theta_min_rad", &r.arm.geometry.theta_min_rad, A},
      {"arm", "theta_max_rad", &r.arm.geometry.theta_max_rad, A},
      {"arm", "inertia_kg_m2", &r.arm.inertia_kg_m2, P},
      {"arm", "mass_kg", &r.arm.mass_kg, N},
      {"arm", "center_of_mass_m", &r.arm.center_of_mass_m, N},
      {"arm", "viscous_Nms_per_rad", &r.arm.viscous_Nms_per_rad, N},
      {"line", "length_m", &r.line.length_m, P},
      {"line", "inner_diameter_m", &r.line.inner_diameter_m, P},
      {"line", "wave_speed_m_per_s", &r.line.wave_speed_m_per_s, P},
      {"supply", "pump_flow_m3_per_s", &r.supply.pump_flow_m3_per_s, P},
      {"supply", "relief_override_Pa_s_per_m3", &r.supply.relief_override_Pa_s_per_m3, P},
      {"supply", "tank_pressure_Pa", &r.supply.tank_pressure_Pa, N},
      {"supply", "load_valve_override_Pa_s_per_m3", &r.supply.load_valve_override_Pa_s_per_m3, P},
      {"sensors", "lvdt_noise_m", &r.sensors.lvdt_noise_m, N},
      {"sensors", "lvdt_quantum_m", &r.sensors.lvdt_quantum_m, N},
      {"sensors", "pressure_noise_Pa", &r.sensors.pressure_noise_Pa, N},
      {"sensors", "pressure_quantum_Pa", &r.sensors.pressure_quantum_Pa, N},
      {"sensors", "mains_amplitude_Pa", &r.sensors.mains_amplitude_Pa, N},
      {"sensors", "mains_frequency_Hz", &r.sensors.mains_frequency_Hz, N},
      {"sensors", "flow_time_constant_s", &r.sensors.flow_time_constant_s, N},
      {"sensors", "flow_floor_m3_per_s", &r.sensors.flow_floor_m3_per_s, N},
      {"sensors", "flow_quantum_m3_per_s", &r.sensors.flow_quantum_m3_per_s, N},
      {"sensors", "flow_noise_fraction", &r.sensors.flow_noise_fraction, N},
      {"sensors", "flow_spike_probability", &r.sensors.flow_spike_probability, N},
      {"sensors", "flow_spike_fraction", &r.sensors.flow_spike_fraction, N},
      {"sensors", "flow_full_scale_m3_per_s", &r.sensors.flow_full_scale_m3_per_s, P},
      {"sensors", "rvdt_noise_rad", &r.sensors.rvdt_noise_rad, N},
      {"sensors", "rvdt_quantum_rad", &r.sensors.rvdt_quantum_rad, N},
      {"sensors", "cylinder_lvdt_noise_m", &r.sensors.cylinder_lvdt_noise_m, N},
      {"sensors", "cylinder_lvdt_quantum_m", &r.sensors.cylinder_lvdt_quantum_m, N},
      {"sensors", "thermocouple_noise_degC", &r.sensors.thermocouple_noise_degC, N},
      {"sensors", "thermocouple_quantum_degC", &r.sensors.thermocouple_quantum_degC, N},
      {"integration", "control_period_s", &r.integration.control_period_s, P},
  };
}

}  // namespace

Rig DefaultRig() {
  Rig r;
  r.primary_stage = {thesis::kPrimaryGainSlope_per_V,
                     thesis::kPrimaryGainOffset_Pa_per_V,
                     thesis::kPrimaryTimeConstant_s,
                     thesis::kPrimaryLinearRange_V,
                     0.02,  // loop 0.04 V wide: 1.3 % of the 3 V range (< 2 %, Sec. 2.2.1.5)
                     thesis::kTemperatureFactorC2_per_degC2,
                     thesis::kTemperatureFactorC1_per_degC,
                     thesis::kTemperatureFactorC0,
                     kPrimaryTestTemperature_degC};
  r.main_stage = {thesis::kSpoolMass_kg,
                  thesis::kEffectiveDamping_Ns_per_m,
                  thesis::kSpringRate_N_per_m,
                  thesis::kPilotArea_m2,
                  0.8,  // stiction: no motion at 0.5 V below ~28.5 degC (Fig. 2.23)
                  0.5,
                  kTravelLimit_m};
  // Flow law geometry chosen so that flows stay below 20 L/min up to x = 2.6 mm at 3.5 MPa
  // (the arm's range, Sec. 3.2.3) with the abrupt change at 1.3 mm.
  r.metering_edge = {.overlap_m = 0.2e-3,
                     .notch_end_m = 1.3e-3,
                     .notch_area_gradient_m = 1.2e-4,
                     .full_area_gradient_m = 5e-3,
                     .discharge_coefficient = 0.61,
                     .critical_flow_number = 1000.0,
                     .radial_clearance_m = 5e-6,
                     .spool_diameter_m = 9.5e-3,
                     .min_seal_length_m = 50e-6};
  r.cylinder = {.bore_m = 38.1e-3,  // 1.5 in x 0.75 in rod
                .rod_m = 19.05e-3,
                .dead_volume_m3 = 2e-5,
                .viscous_Ns_per_m = 2000.0,
                .coulomb_N = 100.0,
                .coulomb_velocity_m_per_s = 1e-3};
  r.arm = {.geometry = ArmGeometry{0.35, 0.30, 0.05, kArmThetaMin_rad, kArmThetaMax_rad},
           .inertia_kg_m2 = 45.0,
           .mass_kg = 100.0,  // arm and payload: load pressures of a few MPa, as in Sec. 3.3.1
           .center_of_mass_m = 0.6,
           .viscous_Nms_per_rad = 20.0};
  // Hose compliance lowers the wave speed: 5 m / 500 m/s = 10 ms transmission delay.
  r.line = {.length_m = 5.0, .inner_diameter_m = 6.35e-3, .wave_speed_m_per_s = 500.0};
  r.supply = {.pump_flow_m3_per_s = 6.67e-4,         // 40 L/min
              .relief_override_Pa_s_per_m3 = 4.5e8,  // 0.3 MPa at full pump flow
              .tank_pressure_Pa = 0.1e6,
              .load_valve_override_Pa_s_per_m3 = 3e8};
  r.sensors = {.lvdt_noise_m = 2e-6,
               .lvdt_quantum_m = 1e-6,
               .pressure_noise_Pa = 7e3,  // the thesis's 0.034 MPa spread ~ +-2.5 sigma
               .pressure_quantum_Pa = 1e3,
               .mains_amplitude_Pa = 10e3,
               .mains_frequency_Hz = 60.0,
               .flow_time_constant_s = 0.05,
               .flow_floor_m3_per_s = 8.3e-6,  // 0.5 L/min
               .flow_quantum_m3_per_s = 8.3e-7,
               .flow_noise_fraction = 0.005,
               .flow_spike_probability = 5e-4,
               .flow_spike_fraction = 0.2,
               .flow_full_scale_m3_per_s = 6.67e-4,
               .rvdt_noise_rad = 0.05 * kDegree_rad,
               .rvdt_quantum_rad = 0.01 * kDegree_rad,
               .cylinder_lvdt_noise_m = 20e-6,
               .cylinder_lvdt_quantum_m = 10e-6,
               .thermocouple_noise_degC = 0.1,
               .thermocouple_quantum_degC = 0.1};
  r.integration = {kControlPeriod_s, 10};
  return r;
}

Expected<void> Rig::Validate() const {
  for (const auto& field : Fields(*this)) {
    const double v = *field.value;
    const bool ok =
        std::isfinite(v) && (field.range == Range::kAny || (field.range == Range::kPositive ? v > 0.0 : v >= 0.0));
    if (!ok) {
      return BadInput(std::string("rig: ") + field.section + "." + field.key + " must be " +
                      (field.range == Range::kPositive ? "positive" : "finite and >= 0") + ", got " +
                      std::to_string(v));
    }
  }
  if (integration.substeps < 1) return BadInput("rig: integration.substeps must be >= 1");
  if (cylinder.rod_m >= cylinder.bore_m) return BadInput("rig: cylinder.rod_m must be below bore_m");
  if (metering_edge.notch_end_m < metering_edge.overlap_m) {
    return BadInput("rig: metering_edge.notch_end_m must not be below overlap_m");
  }
  // K_T (valve_stages.h) needs the printed parabola's shape: a maximum, real roots, and the
  // full-gain temperature above the vertex.
  const PrimaryStageParameters& p = primary_stage;
  const double discriminant =
      p.temperature_c1_per_degC * p.temperature_c1_per_degC - 4.0 * p.temperature_c2_per_degC2 * p.temperature_c0;
  if (!(p.temperature_c2_per_degC2 < 0.0 && discriminant > 0.0 &&
        p.full_gain_temperature_degC > -p.temperature_c1_per_degC / (2.0 * p.temperature_c2_per_degC2))) {
    return BadInput(
        "rig: primary_stage temperature law needs c2 < 0, real roots and "
        "full_gain_temperature_degC above its vertex");
  }
  if (sensors.flow_spike_probability > 1.0) {
    return BadInput("rig: sensors.flow_spike_probability must be at most 1");
  }
  return arm.geometry.Validate();
}

nlohmann::ordered_json RigToJson(const Rig& rig) {
  nlohmann::ordered_json document;
  document["schema"] = SchemaName(kRigKind, kRigVersion);
  for (const auto& field : Fields(rig)) document[field.section][field.key] = *field.value;
  document["integration"]["substeps"] = rig.integration.substeps;
  return document;
}

Expected<Rig> RigFromJson(const nlohmann::ordered_json& document, const std::string& source) {
  Rig rig = DefaultRig();
  auto fields = Fields(rig);
  for (const auto& [section, members] : document.items()) {
    if (section == "schema") continue;
    if (!members.is_object()) return BadInput(source + ": \"" + section + "\" must be an object");
    for (const auto& [key, value] : members.items()) {
      if (section == "integration" && key == "substeps") {
        if (!value.is_number_integer()) return BadInput(source + ": integration.substeps must be an integer");
        // Range-checked before the conversion: 4294967297 must not wrap around to 1.
        constexpr auto kMax = std::numeric_limits<int>::max();
        const bool fits = value.is_number_unsigned() ? value.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax)
                                                     : value.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                                           value.get<std::int64_t>() <= kMax;
        if (!fits) {
          return BadInput(source + ": integration.substeps must be an integer of at most " + std::to_string(kMax) +
                          ", found " + value.dump());
        }
        rig.integration.substeps = value.get<int>();
        continue;
      }
      const auto found = std::find_if(fields.begin(), fields.end(),
                                      [&](const auto& f) { return section == f.section && key == f.key; });
      if (found == fields.end()) {
        return BadInput(source + ": unknown rig parameter \"" + section + "." + key + "\"");
      }
      if (!value.is_number()) return BadInput(source + ": " + section + "." + key + " must be a number");
      *found->value = value.get<double>();
    }
  }
  if (Expected<void> valid = rig.Validate(); !valid) {
    return BadInput(source + ": " + valid.error().message);
  }
  return rig;
}

Expected<Rig> ReadRig(const std::string& path) {
  if (path.empty()) return DefaultRig();
  Expected<nlohmann::ordered_json> document = ReadDocument(path, kRigKind, kRigVersion);
  if (!document) return std::unexpected(document.error());
  return RigFromJson(*document, path);
}

}  // namespace valvemap::sim

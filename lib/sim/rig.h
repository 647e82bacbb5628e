// The virtual rig's description: every physical parameter of valve, fluid, load, lines, supply,
// sensors and integration, in SI, with the source thesis's values as defaults (DefaultRig) and
// the rest chosen plausibly and documented in data/README.md. Read from and written to a JSON
// document "valvemap/rig/1" (data/rig/thesis.json is DefaultRig written out):
//   {"schema": "valvemap/rig/1", "primary_stage": {"gain_slope_per_V": 0.0158, ...}, ...}
// Every field is optional in a file (missing ones keep their default); an unknown section or
// field is an error naming it, so a misspelt parameter is never silently ignored.
//
// The simulator is part of the toolkit's test bench, not of its conclusions: it never uses the
// fitters (ARCHITECTURE.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "base/error.h"
#include "kinematics/arm_kinematics.h"

namespace valvemap::sim {

// Hydraulic oil (ISO VG 32 mineral oil).
struct FluidParameters {
  double density_kg_per_m3 = 870.0;
  double viscosity_m2_per_s = 32e-6;  // kinematic viscosity at reference_temperature_degC
  double reference_temperature_degC = 40.0;
  double viscosity_slope_per_degC = 0.0297;  // nu = nu_ref exp(-s (T - T_ref)); VG 32: 32 cSt at 40 C, 5.4 at 100 C
  double bulk_modulus_Pa = 1.4e9;            // oil in steel: cylinder chambers
};

// Primary (jet-diverter) stage: dP = K_p(Ps) K_T(T) V through a first-order lag (eqs 2.17, 2.19,
// 2.28), with saturation and hysteresis (Sec. 2.2.1.5).
struct PrimaryStageParameters {
  double gain_slope_per_V = 0.0;         // a of K_p = a Ps + b (eq 2.17)
  double gain_offset_Pa_per_V = 0.0;     // b
  double time_constant_s = 0.0;          // tau_p (eq 2.19)
  double saturation_V = 0.0;             // linear for |V| <= this; clamped beyond
  double hysteresis_half_width_V = 0.0;  // play (backlash) on the command: loop width 2x this
  // K_T(T) = c2 T^2 + c1 T + c0 (eq 2.28, T in degC) on its rising branch; see TemperatureFactor.
  double temperature_c2_per_degC2 = 0.0;
  double temperature_c1_per_degC = 0.0;
  double temperature_c0 = 0.0;
  double full_gain_temperature_degC = 0.0;  // K_T = 1 here and above (primary tests' 38 degC)
};

// Main stage: m x'' + beta* x' + k x = A_p dP - friction (eq 2.34), travel limits.
struct MainStageParameters {
  double mass_kg = 0.0;
  double damping_Ns_per_m = 0.0;  // beta* (eq 2.35)
  double spring_N_per_m = 0.0;
  double pilot_area_m2 = 0.0;   // A_p
  double stiction_N = 0.0;      // break-away force: a spool at rest stays below it
  double coulomb_N = 0.0;       // sliding friction, opposing the motion
  double travel_limit_m = 0.0;  // |x| <= this (Sec. 2.2.3.2: 4 mm)
};

// Geometry of one metering edge of the spool (all four edges are alike: a critically lapped,
// symmetric spool). Opening u = |x| - overlap on the edge that x opens. Flow area rises slowly
// through the notches, then fast once the full edge opens at notch_end_m: the thesis's abrupt
// change between 1.2 and 1.4 mm (Sec. 3.2.3).
struct MeteringEdgeParameters {
  double overlap_m = 0.0;              // closed for |x| below this (leakage only)
  double notch_end_m = 0.0;            // spool position where the full edge starts to open
  double notch_area_gradient_m = 0.0;  // dA/dx through the notches [m^2/m]
  double full_area_gradient_m = 0.0;   // dA/dx of the full annular edge [m^2/m]
  double discharge_coefficient = 0.0;  // turbulent limit Cd_inf
  double critical_flow_number = 0.0;   // lambda_crit of Cd = Cd_inf tanh(2 lambda / lambda_crit)
  double radial_clearance_m = 0.0;     // spool-bore clearance: laminar leakage when covered
  double spool_diameter_m = 0.0;
  double min_seal_length_m = 0.0;  // shortest leakage path (an edge just covered)
};

// Double-acting cylinder: cap side A (port A of the valve), rod side B.
struct CylinderParameters {
  double bore_m = 0.0;
  double rod_m = 0.0;
  double dead_volume_m3 = 0.0;    // per chamber, at its end of stroke (fittings, ports)
  double viscous_Ns_per_m = 0.0;  // seal friction
  double coulomb_N = 0.0;
  double coulomb_velocity_m_per_s = 0.0;  // width of the tanh used for the Coulomb term
};

// The single-link arm (Ch. 4) with its gravity load.
struct ArmParameters {
  ArmGeometry geometry;           // link lengths, range -18.5..28.75 deg
  double inertia_kg_m2 = 0.0;     // about the pivot C, payload included
  double mass_kg = 0.0;           // arm + payload
  double center_of_mass_m = 0.0;  // from C along the arm
  double viscous_Nms_per_rad = 0.0;
};

// Hose from valve port to cylinder port (both alike): lossless transmission line (method of
// characteristics), delay = length / wave_speed, characteristic impedance rho c / area.
struct LineParameters {
  double length_m = 0.0;
  double inner_diameter_m = 0.0;
  double wave_speed_m_per_s = 0.0;  // sqrt(effective bulk modulus / rho), lowered by hose compliance
};

// Pump (fixed displacement, flow limit) with a relief valve setting the supply pressure; tank.
// The supply node is algebraic (its volume's time constant is far below the control period):
// pump flow = relief flow + valve flow, the relief set so that the supply pressure equals the
// procedure's set point when the valve draws nothing.
struct SupplyParameters {
  double pump_flow_m3_per_s = 0.0;
  double relief_override_Pa_s_per_m3 = 0.0;  // pressure rise above cracking per relief flow
  double tank_pressure_Pa = 0.0;
  // Load valve of the static-flow test (Fig. 3.2): a relief valve on port A set to the load
  // pressure, override per flow.
  double load_valve_override_Pa_s_per_m3 = 0.0;
};

// Instruments. Noise is Gaussian, standard deviations given.
struct SensorParameters {
  double lvdt_noise_m = 0.0;  // spool LVDT
  double lvdt_quantum_m = 0.0;
  double pressure_noise_Pa = 0.0;  // each pressure transducer
  double pressure_quantum_Pa = 0.0;
  double mains_amplitude_Pa = 0.0;  // 60 Hz pickup on the pressure channels (Sec. 2.2.2.1)
  double mains_frequency_Hz = 0.0;
  double flow_time_constant_s = 0.0;  // flow meter lag
  double flow_floor_m3_per_s = 0.0;   // reads 0 below this (resolution floor, Fig. 3.3 note)
  double flow_quantum_m3_per_s = 0.0;
  double flow_noise_fraction = 0.0;     // relative noise of the reading
  double flow_spike_probability = 0.0;  // per sample
  double flow_spike_fraction = 0.0;     // a spike adds this fraction of full scale
  double flow_full_scale_m3_per_s = 0.0;
  double rvdt_noise_rad = 0.0;
  double rvdt_quantum_rad = 0.0;
  double cylinder_lvdt_noise_m = 0.0;
  double cylinder_lvdt_quantum_m = 0.0;
  double thermocouple_noise_degC = 0.0;
  double thermocouple_quantum_degC = 0.0;
};

// Integration: the controller and the sensors run every control period; the hydraulics in
// substeps of it (the valve stages are discretised exactly for any step).
struct IntegrationParameters {
  double control_period_s = 0.0;  // 1 ms (Sec. 2.3)
  int substeps = 0;               // hydraulic substeps per control period
};

struct Rig {
  FluidParameters fluid;
  PrimaryStageParameters primary_stage;
  MainStageParameters main_stage;
  MeteringEdgeParameters metering_edge;
  CylinderParameters cylinder;
  ArmParameters arm;
  LineParameters line;
  SupplyParameters supply;
  SensorParameters sensors;
  IntegrationParameters integration;

  // kBadInput error naming the first parameter that is out of its physical range.
  Expected<void> Validate() const;
};

// The thesis's rig: valve numbers from the thesis (stage/thesis_parameters.h, one place), the
// rest (load, lines, sensors, flow-law geometry) plausible values documented in data/README.md.
Rig DefaultRig();

// The rig as a "valvemap/rig/1" document (no provenance block: it is an input, not a result).
nlohmann::ordered_json RigToJson(const Rig& rig);

// Overrides the defaults with the fields of `document`; `source` names it in messages.
Expected<Rig> RigFromJson(const nlohmann::ordered_json& document, const std::string& source);

// Reads a rig file (ReadDocument: file:line:column on a syntax error), then RigFromJson and
// Validate. An empty path gives DefaultRig().
Expected<Rig> ReadRig(const std::string& path);

}  // namespace valvemap::sim

// The virtual rig: the two-stage valve (valve_stages.h), its physical flow law
// (spool_flow_law.h), a hydraulic circuit on its ports, the supply and the instruments, stepped
// one control period at a time with the command a controller chose from the readings.
//
// Circuits (the thesis's apparatus):
//  - kPortsBlocked: A and B plugged (primary-stage and main-stage tests, Ch. 2; ISO 10770-1
//    pressure-gain and internal-leakage tests); no load flow. The meter sits in the tank return:
//    it measures the internal leakage through the spool clearance.
//  - kLoadValve: A -> flow meter -> load (relief) valve set to the load pressure -> tank, B
//    plugged (static flow test, Fig. 3.2). The meter measures the flow out of port A.
//  - kCylinder: A and B through hoses (transmission_line.h) to the cylinder of the arm
//    (cylinder_arm.h). The meter sits at the cylinder's cap port: it sees the flow after the
//    line delay, as the thesis's cylinder-derived flow did (Sec. 3.3.2).
//  - kPortsConnected: A joined to B through the flow meter, no load (ISO 10770-1 flow-versus-
//    command test): the two metering edges P->A and B->T (or P->B and A->T) in series, each
//    taking half the valve drop ps - pt. The meter measures the flow from A to B.
// Supply: pump flow limit and relief valve (rig.h SupplyParameters); the set pressure may be
// changed at any control period (pressure varying over time).
// The valve ports' node pressures are algebraic each substep (flows in = flows out, solved by a
// safeguarded Newton on a strictly monotone residual); the valve stages are exact
// discretisations; the arm and chambers semi-implicit (cylinder_arm.h).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>

#include "sim/cylinder_arm.h"
#include "sim/instruments.h"
#include "sim/plant_state.h"
#include "sim/rig.h"
#include "sim/spool_flow_law.h"
#include "sim/transmission_line.h"
#include "sim/valve_stages.h"

namespace valvemap::sim {

enum class Circuit { kPortsBlocked, kLoadValve, kCylinder, kPortsConnected };

// A controller in the loop: called once per control period with the instruments' readings,
// returns the valve command [V] held over the next period. Closed-loop procedures (and the
// C runtime's controller, wrapped in one of these) plug in here.
using Controller = std::function<double(const SensorReadings&)>;

struct OperatingConditions {
  double supply_Pa = 0.0;  // relief setting: the supply pressure at zero valve flow
  double temperature_degC = 0.0;
  double load_Pa = 0.0;        // kLoadValve: the load valve's cracking pressure
  double arm_angle_rad = 0.0;  // kCylinder: initial arm angle (at rest)
};

class RigSimulator {
 public:
  // `stream` selects the noise stream (one per run of a procedure). Precondition: rig valid.
  RigSimulator(const Rig& rig, Circuit circuit, const OperatingConditions& conditions, std::uint64_t seed,
               std::uint64_t stream);

  void SetSupplyPressure(double supply_Pa) { conditions_.supply_Pa = supply_Pa; }
  void SetLoadPressure(double load_Pa) { conditions_.load_Pa = load_Pa; }
  // The valve's flow-gain factor from now on (sim/flow_gain_drift.h; 1 unless set).
  void SetFlowGain(double factor) { flow_law_.SetFlowGain(factor); }

  // The instruments' readings now (draws noise: call once per control period).
  SensorReadings Sense();
  // Advances one control period with `command_V` held.
  void Advance(double command_V);

  const PlantState& truth() const { return truth_; }
  const Rig& rig() const { return rig_; }
  double cylinder_cap_area_m2() const;
  // The line delay actually simulated (whole substeps), kCylinder only [s].
  double line_delay_s() const;

 private:
  void Substep(double command_V, double dt);
  double SolveSupply(double x_m) const;
  void UpdateTruth(double command_V);

  Rig rig_;
  Circuit circuit_;
  OperatingConditions conditions_;
  ValveStages valve_;
  SpoolFlowLaw flow_law_;
  Instruments instruments_;
  std::optional<TransmissionLine> line_a_;
  std::optional<TransmissionLine> line_b_;
  std::optional<CylinderArm> arm_;
  PlantState truth_;
  double t_s_ = 0.0;
  double supply_Pa_ = 0.0;
  double port_a_Pa_ = 0.0;
  double port_b_Pa_ = 0.0;
  double valve_flow_a_ = 0.0;
  double p_to_a_ = 0.0;
  double a_to_t_ = 0.0;
  double cylinder_flow_a_ = 0.0;
  double tank_return_ = 0.0;
};

}  // namespace valvemap::sim

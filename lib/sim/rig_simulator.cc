#include "sim/rig_simulator.h"

#include <algorithm>
#include <cmath>

namespace valvemap::sim {
namespace {

struct Residual {
  double value;       // flow balance [m^3/s]
  double derivative;  // d value / d p [m^3/(s Pa)], < 0
};

// Root of a strictly decreasing residual r(p) on [lo, hi] with r(lo) >= 0 >= r(hi): Newton from
// `guess`, falling back to bisection whenever a step would leave the shrinking bracket. Node
// pressures are wanted to a millipascal (1e-10 of the working range).
template <typename F>
double SolveNode(const F& residual, double lo, double hi, double guess) {
  constexpr double kTolerance_Pa = 1e-3;
  constexpr int kMaxIterations = 100;  // bisection alone halves 1e8 Pa to 1e-3 Pa in 37
  double p = std::clamp(guess, lo, hi);
  for (int i = 0; i < kMaxIterations; ++i) {
    const Residual r = residual(p);
    if (r.value == 0.0) return p;
    (r.value > 0.0 ? lo : hi) = p;
    double next = p - r.value / r.derivative;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - p) < kTolerance_Pa || hi - lo < kTolerance_Pa) return next;
    p = next;
  }
  return p;
}

}  // namespace

RigSimulator::RigSimulator(const Rig& rig, Circuit circuit, const OperatingConditions& conditions, std::uint64_t seed,
                           std::uint64_t stream)
    : rig_(rig),
      circuit_(circuit),
      conditions_(conditions),
      // Only the cylinder circuit has dynamics between control instants besides the valve
      // stages, which are exact for any step: the other circuits take one substep per period.
      valve_(rig.primary_stage, rig.main_stage,
             rig.integration.control_period_s / (circuit == Circuit::kCylinder ? rig.integration.substeps : 1)),
      flow_law_(rig.metering_edge, rig.fluid),
      instruments_(rig.sensors, rig.integration.control_period_s, seed, stream) {
  VALVEMAP_CHECK(rig.Validate().has_value());
  flow_law_.SetTemperature(conditions.temperature_degC);
  supply_Pa_ = conditions.supply_Pa;
  const double tank = rig.supply.tank_pressure_Pa;
  // The plugged or loaded ports start half way between tank and supply; so does the rod side
  // of the cylinder, whose cap side starts at the pressure holding the arm still (or the rod
  // side's, if that is higher): the arm starts at rest, the hoses at the chambers' pressures.
  port_a_Pa_ = port_b_Pa_ = 0.5 * (tank + conditions.supply_Pa);
  if (circuit == Circuit::kCylinder) {
    const double dt = rig.integration.control_period_s / rig.integration.substeps;
    port_a_Pa_ = std::max(port_b_Pa_, CylinderArm::HoldingCapPressure(rig, conditions.arm_angle_rad, port_b_Pa_));
    line_a_.emplace(rig.line, rig.fluid, dt, port_a_Pa_);
    line_b_.emplace(rig.line, rig.fluid, dt, port_b_Pa_);
    arm_.emplace(rig, conditions.arm_angle_rad, port_a_Pa_, port_b_Pa_);
  }
  UpdateTruth(0.0);
}

double RigSimulator::cylinder_cap_area_m2() const { return arm_ ? arm_->cap_area_m2() : 0.0; }
double RigSimulator::line_delay_s() const { return line_a_ ? line_a_->delay_s() : 0.0; }

double RigSimulator::SolveSupply(double x_m) const {
  // Pump flow = relief flow + valve flow. The relief cracks at p_set - R Q_pump so that the
  // supply sits at the set pressure when the valve draws nothing.
  const SupplyParameters& s = rig_.supply;
  const double crack = conditions_.supply_Pa - s.relief_override_Pa_s_per_m3 * s.pump_flow_m3_per_s;
  const auto residual = [&](double p) {
    const EdgeFlow to_a = flow_law_.Edge(x_m, p - port_a_Pa_);
    const EdgeFlow to_b = flow_law_.Edge(-x_m, p - port_b_Pa_);
    const bool relieving = p > crack;
    const double relief = relieving ? (p - crack) / s.relief_override_Pa_s_per_m3 : 0.0;
    return Residual{
        s.pump_flow_m3_per_s - relief - to_a.q_m3_per_s - to_b.q_m3_per_s,
        -(relieving ? 1.0 / s.relief_override_Pa_s_per_m3 : 0.0) - to_a.dq_ddp_m3_per_s_Pa - to_b.dq_ddp_m3_per_s_Pa};
  };
  return SolveNode(residual, std::min({port_a_Pa_, port_b_Pa_, crack}),
                   std::max({port_a_Pa_, port_b_Pa_, conditions_.supply_Pa}), supply_Pa_);
}

void RigSimulator::Substep(double command_V, double dt) {
  const double tank = rig_.supply.tank_pressure_Pa;
  // The supply uses the previous substep's port pressures (one substep of lag, far below every
  // time constant of the circuit); the ports then use this supply.
  supply_Pa_ = SolveSupply(valve_.spool_m());
  valve_.Step(command_V, supply_Pa_, conditions_.temperature_degC);
  const double x = valve_.spool_m();
  const double ps = supply_Pa_;

  // Port node: flow in from P minus flow out to T equals the flow into the load, whose
  // pressure/flow characteristic is `load` (value, slope) at pressure p.
  const auto solve_port = [&](double edge_sign, double guess, double low, double high, const auto& load) {
    const auto residual = [&](double p) {
      const EdgeFlow in = flow_law_.Edge(edge_sign * x, ps - p);
      const EdgeFlow out = flow_law_.Edge(-edge_sign * x, p - tank);
      const Residual l = load(p);
      return Residual{in.q_m3_per_s - out.q_m3_per_s - l.value,
                      -in.dq_ddp_m3_per_s_Pa - out.dq_ddp_m3_per_s_Pa - l.derivative};
    };
    return SolveNode(residual, std::min({tank, ps, low}), std::max({tank, ps, high}), guess);
  };
  const auto plugged = [](double) { return Residual{0.0, 0.0}; };

  switch (circuit_) {
    case Circuit::kPortsBlocked:
      port_a_Pa_ = solve_port(1.0, port_a_Pa_, tank, ps, plugged);
      port_b_Pa_ = solve_port(-1.0, port_b_Pa_, tank, ps, plugged);
      break;
    case Circuit::kLoadValve: {
      const double crack = conditions_.load_Pa;
      const double r = rig_.supply.load_valve_override_Pa_s_per_m3;
      const auto load_valve = [&](double p) {
        return p > crack ? Residual{(p - crack) / r, 1.0 / r} : Residual{0.0, 0.0};
      };
      port_a_Pa_ = solve_port(1.0, port_a_Pa_, crack, ps, load_valve);
      port_b_Pa_ = solve_port(-1.0, port_b_Pa_, tank, ps, plugged);
      break;
    }
    case Circuit::kCylinder: {
      const double z = line_a_->impedance_Pa_s_per_m3();
      const double wave_a = line_a_->valve_end_wave_Pa(), wave_b = line_b_->valve_end_wave_Pa();
      const auto hose = [z](double wave) { return [z, wave](double p) { return Residual{(p - wave) / z, 1.0 / z}; }; };
      port_a_Pa_ = solve_port(1.0, port_a_Pa_, wave_a, wave_a, hose(wave_a));
      port_b_Pa_ = solve_port(-1.0, port_b_Pa_, wave_b, wave_b, hose(wave_b));
      const double cyl_wave_a = line_a_->cylinder_end_wave_Pa();
      const double cyl_wave_b = line_b_->cylinder_end_wave_Pa();
      arm_->Step(cyl_wave_a, cyl_wave_b, z, dt);
      const double q1_a = (port_a_Pa_ - wave_a) / z, q1_b = (port_b_Pa_ - wave_b) / z;
      const double q2_a = (arm_->chamber_a_Pa() - cyl_wave_a) / z;
      const double q2_b = (arm_->chamber_b_Pa() - cyl_wave_b) / z;
      line_a_->Advance(port_a_Pa_, q1_a, arm_->chamber_a_Pa(), q2_a);
      line_b_->Advance(port_b_Pa_, q1_b, arm_->chamber_b_Pa(), q2_b);
      cylinder_flow_a_ = -q2_a;
      break;
    }
    case Circuit::kPortsConnected: {
      // One node: both ports at the meter's pressure; the flows in through P->A and P->B equal
      // those out through A->T and B->T.
      const auto residual = [&](double p) {
        const EdgeFlow in_a = flow_law_.Edge(x, ps - p), in_b = flow_law_.Edge(-x, ps - p);
        const EdgeFlow out_a = flow_law_.Edge(-x, p - tank), out_b = flow_law_.Edge(x, p - tank);
        return Residual{
            in_a.q_m3_per_s + in_b.q_m3_per_s - out_a.q_m3_per_s - out_b.q_m3_per_s,
            -in_a.dq_ddp_m3_per_s_Pa - in_b.dq_ddp_m3_per_s_Pa - out_a.dq_ddp_m3_per_s_Pa - out_b.dq_ddp_m3_per_s_Pa};
      };
      port_a_Pa_ = port_b_Pa_ = SolveNode(residual, std::min(tank, ps), std::max(tank, ps), port_a_Pa_);
      break;
    }
  }
  p_to_a_ = flow_law_.Edge(x, ps - port_a_Pa_).q_m3_per_s;
  a_to_t_ = flow_law_.Edge(-x, port_a_Pa_ - tank).q_m3_per_s;
  valve_flow_a_ = p_to_a_ - a_to_t_;
  tank_return_ = a_to_t_ + flow_law_.Edge(x, port_b_Pa_ - tank).q_m3_per_s;
  t_s_ += dt;
}

SensorReadings RigSimulator::Sense() { return instruments_.Read(truth_); }

void RigSimulator::Advance(double command_V) {
  const int substeps = circuit_ == Circuit::kCylinder ? rig_.integration.substeps : 1;
  const double dt = rig_.integration.control_period_s / substeps;
  for (int i = 0; i < substeps; ++i) Substep(command_V, dt);
  UpdateTruth(command_V);
}

void RigSimulator::UpdateTruth(double command_V) {
  PlantState& s = truth_;
  s.t_s = t_s_;
  s.command_V = command_V;
  s.spool_m = valve_.spool_m();
  s.pilot_pressure_Pa = valve_.pilot_pressure_Pa();
  s.supply_Pa = supply_Pa_;
  s.port_a_Pa = port_a_Pa_;
  s.port_b_Pa = port_b_Pa_;
  s.tank_Pa = rig_.supply.tank_pressure_Pa;
  s.meter_in_drop_Pa = s.spool_m >= 0.0 ? supply_Pa_ - port_a_Pa_ : supply_Pa_ - port_b_Pa_;
  s.valve_flow_m3_per_s = valve_flow_a_;
  s.p_to_a_m3_per_s = p_to_a_;
  s.a_to_t_m3_per_s = a_to_t_;
  s.tank_return_m3_per_s = tank_return_;
  s.metered_flow_m3_per_s = circuit_ == Circuit::kCylinder       ? cylinder_flow_a_
                            : circuit_ == Circuit::kPortsBlocked ? tank_return_
                                                                 : valve_flow_a_;
  s.cylinder_m = arm_ ? arm_->extension_m() : 0.0;
  s.angle_rad = arm_ ? arm_->theta_rad() : 0.0;
  s.temperature_degC = conditions_.temperature_degC;
}

}  // namespace valvemap::sim

#include "sim/rig_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kinematics/arm_kinematics.h"
#include "sim/procedures.h"
#include "sim/spool_controller.h"
#include "tolerance.h"

namespace valvemap::sim {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kMm = 1e-3;
constexpr double kMPa = 1e6;
constexpr double kDegree_rad = std::numbers::pi / 180.0;

// Checked: eq 4.11 (lib/kinematics) gives the simulated geometry's cylinder length to 1e-9 m.
TEST(ArmGeometry, Eq411MatchesTheSimulatedPivotsTo1nm) {
  const ArmGeometry g = DefaultRig().arm.geometry;
  constexpr double kGeometryAgreement_m = 1e-9;
  for (double theta = g.theta_min_rad; theta <= g.theta_max_rad + 1e-12; theta += 0.25 * kDegree_rad) {
    EXPECT_TRUE(IsNearAbsolute(CylinderLengthFromAngle(g, theta), PinDistance(g, theta), kGeometryAgreement_m,
                               "l_AB [m] at " + std::to_string(theta / kDegree_rad) + " deg"));
  }
}

// Checked: the flow at a steady operating point equals the orifice law. In the static-flow
// circuit the port node balances the valve's flow against the load valve's; at the end of every
// load step the load valve's flow, (p1 - p_load) / R, must equal the law at the recorded
// (x, dp): meter-in edge minus the A->T edge's clearance leakage at (p1 - pt).
TEST(RigSimulator, SteadyFlowEqualsTheOrificeLaw) {
  StaticFlowOptions options;
  options.spool_m = {1.0 * kMm, 2.2 * kMm};
  const Expected<std::vector<SimulatedRun>> runs = SimulateStaticFlow(SimulationSetup{}, options);
  ASSERT_TRUE(runs.has_value());
  const Rig rig = DefaultRig();
  SpoolFlowLaw law(rig.metering_edge, rig.fluid);
  law.SetTemperature(options.temperature_degC);
  // The node pressure is solved to 1e-3 Pa; flows move by dQ/dp x that, < 1e-8 of Q.
  constexpr double kNodeSolve = 1e-6;
  for (const SimulatedRun& run : *runs) {
    const auto& x = run.Values("x_true");
    const auto& dp = run.Values("dp_true");
    const auto& p1 = run.Values("p1_true");
    const auto& q = run.Values("q_true");
    for (std::size_t step = 1; step <= options.load_Pa.size(); ++step) {
      const auto i = static_cast<std::size_t>(
          std::lround((static_cast<double>(step) * options.step_duration_s - 0.1) * options.sample_rate_Hz));
      ASSERT_LT(i, q.size());
      const double law_flow =
          law.MeterInFlow(x[i], dp[i]) - law.Edge(-x[i], p1[i] - rig.supply.tank_pressure_Pa).q_m3_per_s;
      const double load_flow = (p1[i] - options.load_Pa[step - 1]) / rig.supply.load_valve_override_Pa_s_per_m3;
      EXPECT_TRUE(IsNearRelative(load_flow, law_flow, kNodeSolve, run.name + " load-valve Q [m^3/s]"));
      EXPECT_TRUE(IsNearRelative(q[i], law_flow, kNodeSolve, run.name + " metered Q [m^3/s]"));
    }
  }
}

// A controller is a plug-in: any callable per control period. Here a plain proportional spool
// loop; the spool must settle where a type-0 loop puts it, x = r L / (1 + L) with the loop gain
// L = P K_p K_T A_p / k, within the LVDT noise.
TEST(RigSimulator, ControllerPlugsInPerControlPeriod) {
  const Rig rig = DefaultRig();
  const double ps = 4.48 * kMPa, reference = 1.0 * kMm, p_gain = 2000.0;
  RigSimulator sim(rig, Circuit::kPortsBlocked, {ps, 38.0, 0.0, 0.0}, 7, 0);
  int calls = 0;
  const Controller controller = [&](const SensorReadings& r) {
    ++calls;
    return p_gain * (reference - r.spool_m);
  };
  for (int k = 0; k < 3000; ++k) sim.Advance(controller(sim.Sense()));
  EXPECT_EQ(calls, 3000);
  const double loop =
      p_gain * PrimaryGain(rig.primary_stage, ps) * rig.main_stage.pilot_area_m2 / rig.main_stage.spring_N_per_m;
  // Hysteresis (h = 0.02 V) and stiction (0.8 N) leave an offset of at most their equivalent
  // spool error; 2 um LVDT noise on top.
  const double offset_bound = rig.primary_stage.hysteresis_half_width_V / p_gain +
                              rig.main_stage.stiction_N / (rig.main_stage.spring_N_per_m * (1.0 + loop)) + 1e-5;
  EXPECT_TRUE(IsNearAbsolute(sim.truth().spool_m, reference * loop / (1.0 + loop), offset_bound, "x [m]"));
}

// The cylinder circuit conserves volume: in steady motion, flow into the cap side equals cap
// area times the cylinder's velocity (compressibility only in transients).
TEST(RigSimulator, CylinderFlowIsAreaTimesVelocityInSteadyMotion) {
  const Rig rig = DefaultRig();
  RigSimulator sim(rig, Circuit::kCylinder, {6.89 * kMPa, 36.0, 0.0, rig.arm.geometry.theta_min_rad}, 3, 0);
  const Controller hold = MakeSpoolPositionController([](double) { return 1.8e-3; }, SpoolLoopGains{}, 1e-3);
  for (int k = 0; k < 1500; ++k) sim.Advance(hold(sim.Sense()));
  const double y0 = sim.truth().cylinder_m;
  double flow = 0.0;
  constexpr int kPeriods = 100;
  for (int k = 0; k < kPeriods; ++k) {
    sim.Advance(hold(sim.Sense()));
    flow += sim.truth().metered_flow_m3_per_s / kPeriods;
  }
  const double velocity = (sim.truth().cylinder_m - y0) / (kPeriods * 1e-3);
  ASSERT_GT(velocity, 0.0);
  // Chamber compression while the load pressure drifts slowly: well under 1 %.
  constexpr double kCompressibility = 0.01;
  EXPECT_TRUE(IsNearRelative(flow, sim.cylinder_cap_area_m2() * velocity, kCompressibility, "cap flow [m^3/s]"));
}

// Ports joined (the flow-versus-command test): the four alike edges split the drop in half, so
// both ports sit midway between supply and tank, and the meter reads the flow through one
// edge at half the drop, Q = Cd A sqrt(2 (drop / 2) / rho) on the full edge (eq 3.2).
TEST(RigSimulator, JoinedPortsSplitTheDropInHalf) {
  const Rig rig = DefaultRig();
  const double ps = 7.1 * kMPa, x = 2.0 * kMm, temperature_degC = 38.0;
  RigSimulator sim(rig, Circuit::kPortsConnected, {ps, temperature_degC, 0.0, 0.0}, 5, 0);
  const Controller hold = MakeSpoolPositionController([x](double) { return x; }, SpoolLoopGains{}, 1e-3);
  for (int k = 0; k < 3000; ++k) sim.Advance(hold(sim.Sense()));
  const PlantState& s = sim.truth();
  const double drop = s.supply_Pa - s.tank_Pa;
  constexpr double kNodeTolerance_Pa = 1.0;  // the node solver's millipascal, and the supply's one-substep lag
  EXPECT_TRUE(IsNearAbsolute(s.port_a_Pa, s.tank_Pa + 0.5 * drop, kNodeTolerance_Pa, "p_A [Pa]"));
  EXPECT_TRUE(IsNearAbsolute(s.port_b_Pa, s.port_a_Pa, kNodeTolerance_Pa, "p_B [Pa]"));
  const MeteringEdgeParameters& e = rig.metering_edge;
  const double area =
      e.notch_area_gradient_m * (e.notch_end_m - e.overlap_m) + e.full_area_gradient_m * (s.spool_m - e.notch_end_m);
  // Cd = Cd_inf: the flow number is far above critical. Besides the orifice, the clearance leaks
  // along the open edge's shortest seal and back along the covered A->T edge (spool_flow_law.h).
  const double viscosity =
      rig.fluid.viscosity_m2_per_s *
      std::exp(-rig.fluid.viscosity_slope_per_degC * (temperature_degC - rig.fluid.reference_temperature_degC));
  const double annulus = std::numbers::pi * e.spool_diameter_m * std::pow(e.radial_clearance_m, 3) * 0.5 * drop /
                         (12.0 * rig.fluid.density_kg_per_m3 * viscosity);
  const double flow = e.discharge_coefficient * area * std::sqrt(drop / rig.fluid.density_kg_per_m3) +
                      annulus / e.min_seal_length_m - annulus / (e.overlap_m + s.spool_m);
  constexpr double kOrificeTolerance = 1e-6;  // tanh(2 lambda / lambda_crit) is 1 - 1e-6 on the full edge
  EXPECT_TRUE(IsNearRelative(s.metered_flow_m3_per_s, flow, kOrificeTolerance, "Q [m^3/s]"));
}

// Ports blocked: the meter in the tank return reads the internal leakage; at null each covered
// edge is an annulus of the overlap's length, P->A and P->B each at half the drop:
// Q = 2 pi D c^3 (drop / 2) / (12 mu overlap) (spool_flow_law.h).
TEST(RigSimulator, BlockedPortsMeterTheLeakageAtNull) {
  const Rig rig = DefaultRig();
  RigSimulator sim(rig, Circuit::kPortsBlocked, {7.1 * kMPa, 40.0, 0.0, 0.0}, 5, 0);
  sim.Advance(0.0);
  const PlantState& s = sim.truth();
  const double c = rig.metering_edge.radial_clearance_m;
  const double mu = rig.fluid.density_kg_per_m3 * rig.fluid.viscosity_m2_per_s;  // at the 40 degC reference
  const double leakage = std::numbers::pi * rig.metering_edge.spool_diameter_m * c * c * c * (s.supply_Pa - s.tank_Pa) /
                         (12.0 * mu * rig.metering_edge.overlap_m);
  constexpr double kLeakageTolerance = 1e-9;
  EXPECT_TRUE(IsNearRelative(s.metered_flow_m3_per_s, leakage, kLeakageTolerance, "leakage [m^3/s]"));
}

}  // namespace
}  // namespace valvemap::sim

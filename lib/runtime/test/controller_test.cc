// Zone check, bidirectional metering, model-reference spool controller, arm kinematics and the
// feedforward step, each against an independent truth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/runtime.h"
#include "runtime_fixture.h"
#include "tolerance.h"

namespace valvemap::testing {
namespace {

// A square zone 1..5 MPa x 1e-4..5e-4 m^3/s with a square hole 2..3 MPa x 2e-4..3e-4, and the
// rectangle 1..2 MPa x 1e-4..5e-4 inside it.
vm_zone SquareZoneWithHole() {
  vm_zone zone{};
  const double dp[] = {1e6, 5e6, 5e6, 1e6, 2e6, 3e6, 3e6, 2e6};
  const double q[] = {1e-4, 1e-4, 5e-4, 5e-4, 2e-4, 2e-4, 3e-4, 3e-4};
  for (int i = 0; i < 8; ++i) {
    zone.dp_Pa[i] = static_cast<vm_real>(dp[i]);
    zone.q_m3_per_s[i] = static_cast<vm_real>(q[i]);
  }
  zone.ring_total = 2;
  zone.ring_start[0] = 0;
  zone.ring_count[0] = 4;
  zone.ring_start[1] = 4;
  zone.ring_count[1] = 4;
  zone.rect_dp_min_Pa = 1e6;
  zone.rect_dp_max_Pa = 2e6;
  zone.rect_q_min_m3_per_s = static_cast<vm_real>(1e-4);
  zone.rect_q_max_m3_per_s = static_cast<vm_real>(5e-4);
  return zone;
}

TEST(ZoneTest, PolygonWithHoleAndRectangle) {
  vm_zone zone = SquareZoneWithHole();
  EXPECT_EQ(vm_in_zone(&zone, 4e6, static_cast<vm_real>(4e-4)), 1);
  EXPECT_EQ(vm_in_zone(&zone, 2.5e6, static_cast<vm_real>(2.5e-4)), 0);  // in the hole
  EXPECT_EQ(vm_in_zone(&zone, 6e6, static_cast<vm_real>(4e-4)), 0);
  EXPECT_EQ(vm_in_zone(&zone, 4e6, static_cast<vm_real>(6e-4)), 0);
  EXPECT_EQ(vm_in_zone(&zone, NAN, static_cast<vm_real>(4e-4)), 0);
  EXPECT_EQ(vm_in_zone_rectangle(&zone, 1.5e6, static_cast<vm_real>(4e-4)), 1);
  EXPECT_EQ(vm_in_zone_rectangle(&zone, 4e6, static_cast<vm_real>(4e-4)), 0);
  zone.ring_total = 0;  // rectangle only
  EXPECT_EQ(vm_in_zone(&zone, 1.5e6, static_cast<vm_real>(4e-4)), 1);
  EXPECT_EQ(vm_in_zone(&zone, 4e6, static_cast<vm_real>(4e-4)), 0);
  zone.empty = 1;
  EXPECT_EQ(vm_in_zone(&zone, 1.5e6, static_cast<vm_real>(4e-4)), 0);
  zone = SquareZoneWithHole();
  zone.ring_start[1] = VM_ZONE_MAX_VERTICES - 2;  // ring running off the arrays: refused
  EXPECT_EQ(vm_in_zone(&zone, 4e6, static_cast<vm_real>(4e-4)), 0);
}

// Fig. 5.7: the sign of the flow picks the edge, its pressure drop and the spool's sign.
TEST(MeteringTest, MeterInAndMeterOutWithBias) {
  const ModifiedOrifice model = ThesisOrifice();
  vm_metering metering{};
  metering.meter_in = RuntimeMap(model);
  metering.meter_out = RuntimeMap(model);
  metering.meter_out_bias_m = static_cast<vm_real>(0.1e-3);
  const vm_real supply = 7e6, blank = 3e6, tank = 0.2e6;
  vm_real spool = 0, dp = 0;
  const vm_real q = static_cast<vm_real>(2e-4);
  vm_spool_from_blank_flow(&metering, q, supply, blank, tank, &spool, &dp);
  EXPECT_EQ(dp, supply - blank);
  EXPECT_GT(spool, 0);
  EXPECT_TRUE(IsNearRelative(model.Flow<double>(spool, supply - blank), q, 1e-4, "meter-in Q [m^3/s]"));

  vm_spool_from_blank_flow(&metering, -q, supply, blank, tank, &spool, &dp);
  EXPECT_EQ(dp, blank - tank);
  EXPECT_LT(spool, 0);
  const double opening = -spool - 0.1e-3;  // without the deadzone bias
  EXPECT_TRUE(IsNearRelative(model.Flow<double>(opening, blank - tank), q, 1e-4, "meter-out Q [m^3/s]"));

  // No flow wanted: null spool, no bias. Supply below the blank side: no meter-in possible.
  EXPECT_EQ(vm_spool_from_blank_flow(&metering, 0, supply, blank, tank, &spool, &dp), VM_OK);
  EXPECT_EQ(spool, 0);
  EXPECT_EQ(vm_spool_from_blank_flow(&metering, q, blank, supply, tank, &spool, &dp), VM_STATUS_DP_NONPOSITIVE);
  EXPECT_EQ(spool, 0);
}

// A reference model with known discrete matrices, and a static plant x(k) = g u(k-1): with P
// only the loop settles at e = x_ref / (1 + P g) (type 0); the integrator removes the error.
vm_spool_controller StaticTestController(double integral_gain) {
  vm_spool_controller p{};
  // First-order model in the first state, x_ref(k+1) = 0.9 x_ref(k) + 0.1 r(k): unit DC gain.
  p.a[0][0] = static_cast<vm_real>(0.9);
  p.b[0] = static_cast<vm_real>(0.1);
  p.c[0] = 1;
  p.proportional_V_per_m = 1000;
  p.integral_V_per_m_s = static_cast<vm_real>(integral_gain);
  p.period_s = static_cast<vm_real>(1e-3);
  p.voltage_min_V = -3;
  p.voltage_max_V = 3;
  p.command_limit_m = static_cast<vm_real>(4e-3);
  return p;
}

double SettledError(const vm_spool_controller& p, double plant_gain_m_per_V, int periods) {
  vm_spool_controller_state state{};
  double x = 0, reference = 0;
  for (int k = 0; k < periods; ++k) {
    vm_real u = 0, r = 0;
    vm_spool_controller_step(&p, &state, static_cast<vm_real>(1e-3), static_cast<vm_real>(x), &u, &r);
    reference = r;
    x = plant_gain_m_per_V * u;
  }
  return reference - x;
}

TEST(SpoolControllerTest, ProportionalErrorAndIntegralAction) {
  constexpr double kPlantGain = 0.5e-3;  // m/V: P g = 0.5, loop pole -0.5
  // After 2000 periods the model (pole 0.9) and the loop have settled to 1e-16 of the step.
  const double expected = 1e-3 / (1.0 + 1000 * kPlantGain);
  EXPECT_TRUE(IsNearRelative(SettledError(StaticTestController(0), kPlantGain, 2000), expected, 64 * kRealEpsilon,
                             "P-only steady error [m]"));
  // PI: closed-loop poles 0.966 and -0.466 (g K_i T = 0.05), so 5000 periods leave 1e-75.
  constexpr double kZeroError_m = 1e-15;  // against a 1 mm command; float: its rounding
  EXPECT_TRUE(IsNearAbsolute(SettledError(StaticTestController(1e5), kPlantGain, 5000), 0,
                             kRealIsDouble ? kZeroError_m : 1e-3 * 64 * kRealEpsilon, "PI steady error [m]"));
}

TEST(SpoolControllerTest, VoltageLimitsAndBadInputs) {
  const vm_spool_controller p = StaticTestController(500);
  vm_spool_controller_state state{};
  vm_real u = 0;
  // Measured 5 mm away from a reference at rest: P e = -5 V, limited to -3 V.
  EXPECT_EQ(vm_spool_controller_step(&p, &state, 0, static_cast<vm_real>(5e-3), &u, 0), VM_STATUS_SATURATED);
  EXPECT_EQ(u, -3);
  EXPECT_EQ(state.integral_V, 0) << "no integration into saturation";
  EXPECT_EQ(vm_spool_controller_step(&p, &state, NAN, 0, &u, 0), VM_STATUS_NONFINITE_INPUT);
  EXPECT_EQ(u, 0);
  EXPECT_EQ(vm_spool_controller_step(&p, &state, 1, 0, &u, 0) & VM_STATUS_CLAMPED, VM_STATUS_CLAMPED);
  vm_spool_controller broken = p;
  broken.voltage_min_V = 5;  // min > max
  EXPECT_EQ(vm_spool_controller_step(&broken, &state, 0, 0, &u, 0), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(u, 0);
}

// Golden vectors against lib/kinematics (the C++ version of eqs 4.11 and 4.21).
TEST(ArmKinematicsTest, MatchesToolkitKinematics) {
  const ArmGeometry g = TestArmGeometry();
  const vm_arm arm = RuntimeArm(g, kTestPistonArea_m2);
  // sin/cos/sqrt of vm_real, a few roundings each.
  const double tolerance = 16 * kRealEpsilon;
  for (int i = 0; i <= 100; ++i) {
    const double theta = g.theta_min_rad + (g.theta_max_rad - g.theta_min_rad) * i / 100.0;
    vm_real length = 0, velocity = 0;
    EXPECT_EQ(vm_actuator_length_from_angle(&arm, static_cast<vm_real>(theta), &length), VM_OK);
    EXPECT_TRUE(IsNearRelative(length, CylinderLengthFromAngle(g, theta), tolerance, "l_AB [m]"));
    EXPECT_EQ(vm_actuator_velocity_from_angular_velocity(&arm, static_cast<vm_real>(theta), static_cast<vm_real>(0.3),
                                                         &velocity),
              VM_OK);
    EXPECT_TRUE(IsNearRelative(velocity, CylinderVelocityFromAngularVelocity(g, theta, 0.3), tolerance, "l_AB' [m/s]"));
  }
  vm_real length = 0;
  EXPECT_EQ(vm_actuator_length_from_angle(&arm, 3.0, &length), VM_STATUS_CLAMPED);
  EXPECT_TRUE(IsNearRelative(length, CylinderLengthFromAngle(g, g.theta_max_rad), tolerance, "l_AB at the stop [m]"));
}

// The feedforward controller on the test arm with the thesis map on both edges, the square zone
// for the meter-in edge and a static spool loop.
vm_feedforward_controller ThesisMapController() {
  const ModifiedOrifice model = ThesisOrifice();
  vm_feedforward_controller c{};
  c.arm = RuntimeArm(TestArmGeometry(), kTestPistonArea_m2);
  c.metering.meter_in = RuntimeMap(model);
  c.metering.meter_out = RuntimeMap(model);
  c.zone = SquareZoneWithHole();
  c.spool = StaticTestController(0);
  return c;
}

TEST(FeedforwardControllerTest, OnePeriodComposesTheStages) {
  const ModifiedOrifice model = ThesisOrifice();
  const ArmGeometry g = TestArmGeometry();
  vm_feedforward_controller c = ThesisMapController();
  vm_feedforward_state state{};
  const vm_feedforward_input in = {static_cast<vm_real>(0.2),    static_cast<vm_real>(0.1), 7e6, 3e6, 0,
                                   static_cast<vm_real>(0.5e-3), static_cast<vm_real>(0.2)};
  vm_feedforward_output out{};
  const vm_status status = vm_feedforward_step(&c, &state, &in, &out);
  // Desired flow = piston area x l_AB' (Sec. 5.2, eq 4.21).
  const double velocity = CylinderVelocityFromAngularVelocity(g, 0.1, 0.2);
  EXPECT_TRUE(IsNearRelative(out.flow_desired_m3_per_s, kTestPistonArea_m2 * velocity, 16 * kRealEpsilon,
                             "desired flow [m^3/s]"));
  // The spool command delivers that flow at the meter-in drop.
  EXPECT_EQ(out.dp_Pa, 4e6);
  EXPECT_TRUE(IsNearRelative(model.Flow<double>(out.spool_command_m, 4e6), out.flow_desired_m3_per_s, 1e-4,
                             "Q at the command [m^3/s]"));
  // First period: the reference model is at rest (x_ref = 0), so u = P (0 - x) = -0.5 V.
  EXPECT_TRUE(IsNearAbsolute(out.voltage_V, -0.5, 1e-12 + 8 * kRealEpsilon, "u [V]"));
  // ~1.2e-4 m^3/s at 4 MPa: inside the test zone's outer ring, outside its hole.
  EXPECT_TRUE(IsNearRelative(out.flow_desired_m3_per_s, 1.2175e-4, 1e-3, "desired flow [m^3/s]"));
  EXPECT_EQ(out.in_zone, 1);
  EXPECT_EQ(status & ~VM_STATUS_OUT_OF_ZONE, VM_OK);  // the opening is below the map's data
  // Retracting at 0.1 MPa of blank pressure: ~1.2e-4 m^3/s at 0.1 MPa is outside the zone.
  const vm_feedforward_input down = {
      static_cast<vm_real>(-0.2), static_cast<vm_real>(0.1), 7e6, static_cast<vm_real>(0.1e6), 0, 0,
      static_cast<vm_real>(-0.2)};
  EXPECT_EQ(vm_feedforward_step(&c, &state, &down, &out) & VM_STATUS_OUT_OF_ZONE, VM_STATUS_OUT_OF_ZONE);
  EXPECT_EQ(out.in_zone, 0);
  EXPECT_LT(out.spool_command_m, 0);
}

// Each edge's flow is checked against its own map's zone: extending against `zone`, retracting
// against `zone_meter_out` (thesis Sec. 3.3 per map).
TEST(FeedforwardControllerTest, RetractionIsCheckedAgainstTheMeterOutZone) {
  vm_feedforward_controller c = ThesisMapController();
  // The meter-out map's zone: 0.05..0.5 MPa x 1e-4..2e-4 m^3/s, where the meter-in zone is not.
  vm_zone out_zone{};
  const double dp[] = {0.05e6, 0.5e6, 0.5e6, 0.05e6}, q[] = {1e-4, 1e-4, 2e-4, 2e-4};
  for (int i = 0; i < 4; ++i) {
    out_zone.dp_Pa[i] = static_cast<vm_real>(dp[i]);
    out_zone.q_m3_per_s[i] = static_cast<vm_real>(q[i]);
  }
  out_zone.ring_total = 1;
  out_zone.ring_count[0] = 4;
  c.zone_meter_out = out_zone;
  vm_feedforward_state state{};
  vm_feedforward_output out{};
  // Retracting at 0.1 MPa of blank pressure, ~1.2e-4 m^3/s: inside the meter-out zone only (the
  // status still says OUT_OF_ZONE: 0.1 MPa is below the map's data domain, valve_map.h).
  const vm_feedforward_input down = {
      static_cast<vm_real>(-0.2), static_cast<vm_real>(0.1), 7e6, static_cast<vm_real>(0.1e6), 0, 0,
      static_cast<vm_real>(-0.2)};
  vm_feedforward_step(&c, &state, &down, &out);
  EXPECT_EQ(out.in_zone, 1);
  EXPECT_EQ(out.dp_Pa, static_cast<vm_real>(0.1e6));
  // Extending at 4 MPa (inside `zone`) still reads `zone`; at 6.9 MPa of drop neither zone holds it.
  const vm_feedforward_input up = {static_cast<vm_real>(0.2), static_cast<vm_real>(0.1), 7e6, 3e6, 0, 0,
                                   static_cast<vm_real>(0.2)};
  vm_feedforward_step(&c, &state, &up, &out);
  EXPECT_EQ(out.in_zone, 1);
  const vm_feedforward_input up_low = {
      static_cast<vm_real>(0.2), static_cast<vm_real>(0.1), 7e6, static_cast<vm_real>(0.1e6), 0, 0,
      static_cast<vm_real>(0.2)};
  EXPECT_EQ(vm_feedforward_step(&c, &state, &up_low, &out) & VM_STATUS_OUT_OF_ZONE, VM_STATUS_OUT_OF_ZONE);
  EXPECT_EQ(out.in_zone, 0);
}

// Preview: the caller passes the desired velocity at t + preview_s; the kinematics (eq 4.21) are
// evaluated at the angle the arm reaches by then, theta + preview_s w_d, kept inside the range.
TEST(FeedforwardControllerTest, PreviewEvaluatesTheKinematicsAheadAndZeroIsTheThesisController) {
  const ArmGeometry g = TestArmGeometry();
  vm_feedforward_controller c = ThesisMapController();
  const double w = 0.2, theta = 0.1, preview = 0.06;
  const vm_feedforward_input in = {static_cast<vm_real>(w), static_cast<vm_real>(theta), 7e6, 3e6, 0, 0,
                                   static_cast<vm_real>(w)};
  vm_feedforward_state state{};
  vm_feedforward_output now{}, ahead{};
  const vm_status status_now = vm_feedforward_step(&c, &state, &in, &now);
  c.preview_s = static_cast<vm_real>(preview);
  vm_feedforward_state state_ahead{};
  const vm_status status_ahead = vm_feedforward_step(&c, &state_ahead, &in, &ahead);
  EXPECT_EQ(status_ahead, status_now);
  EXPECT_TRUE(IsNearRelative(now.flow_desired_m3_per_s,
                             kTestPistonArea_m2 * CylinderVelocityFromAngularVelocity(g, theta, w), 16 * kRealEpsilon,
                             "desired flow, no preview [m^3/s]"));
  EXPECT_TRUE(IsNearRelative(ahead.flow_desired_m3_per_s,
                             kTestPistonArea_m2 * CylinderVelocityFromAngularVelocity(g, theta + preview * w, w),
                             16 * kRealEpsilon, "desired flow at the previewed angle [m^3/s]"));
  EXPECT_NE(ahead.flow_desired_m3_per_s, now.flow_desired_m3_per_s);
  // Near the top stop the prediction stops at the stop, without a CLAMPED flag (the measured
  // angle is inside the range).
  const vm_feedforward_input top = {
      static_cast<vm_real>(w), static_cast<vm_real>(g.theta_max_rad - 1e-3), 7e6, 3e6, 0, 0, static_cast<vm_real>(w)};
  vm_feedforward_state state_top{};
  EXPECT_EQ(vm_feedforward_step(&c, &state_top, &top, &ahead) & VM_STATUS_CLAMPED, 0);
  EXPECT_TRUE(IsNearRelative(ahead.flow_desired_m3_per_s,
                             kTestPistonArea_m2 * CylinderVelocityFromAngularVelocity(g, g.theta_max_rad, w),
                             16 * kRealEpsilon, "desired flow at the stop [m^3/s]"));
  // A negative or non-finite preview is an unusable parameter struct: zero outputs.
  for (const double bad : {-1e-3, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    c.preview_s = static_cast<vm_real>(bad);
    EXPECT_EQ(vm_feedforward_step(&c, &state, &in, &ahead), VM_STATUS_INVALID_ARGUMENT);
    EXPECT_EQ(ahead.voltage_V, 0);
    EXPECT_EQ(ahead.flow_desired_m3_per_s, 0);
  }
}

// An overlapped edge in eq 3.8 form: m = 0, b(x) = C4 + C5 e^{C6 x} with C5 = -C4 e^{-C6 x0}, so
// K = C4 (1 - e^{C6 (x - x0)}) is zero exactly at x0 = 1.3 mm and Q = K x sqrt(dP) rises on the
// whole opening range 1..4 mm (dQ/dx ~ C4 - C5 e^{C6 x} (-1 - C6 x) > 0 for C6 x < -1).
constexpr double kOverlap_m = 1.3e-3;
constexpr double kOverlapC4 = 1e-4, kOverlapC6_per_m = -2000.0;
vm_valve_map OverlappedMap() {
  vm_valve_map map{};
  map.c[3] = static_cast<vm_real>(kOverlapC4);
  map.c[4] = static_cast<vm_real>(-kOverlapC4 * std::exp(-kOverlapC6_per_m * kOverlap_m));
  map.c[5] = static_cast<vm_real>(kOverlapC6_per_m);
  map.spool_min_m = static_cast<vm_real>(1e-3);
  map.spool_max_m = static_cast<vm_real>(4e-3);
  map.domain = {static_cast<vm_real>(1.4e-3), static_cast<vm_real>(4e-3), 1e6, 1e7, 0, static_cast<vm_real>(1e-3)};
  return map;
}

// The opening start is where the map starts to pass flow: x0 on the meter-in side, -(x0 + bias)
// on the meter-out side, the limit of the inverse as the flow tends to 0; none without a drop.
TEST(MeteringTest, OpeningStartIsWhereTheMapStartsToPassFlow) {
  vm_metering metering{};
  metering.meter_in = OverlappedMap();
  metering.meter_out = OverlappedMap();
  metering.meter_out_bias_m = static_cast<vm_real>(0.1e-3);
  const double tolerance = 64 * kRealEpsilon;
  vm_real spool = -1;
  EXPECT_EQ(vm_spool_opening_start(&metering, 1, 7e6, 3e6, 0, &spool), VM_OK);
  EXPECT_TRUE(IsNearRelative(spool, kOverlap_m, tolerance, "meter-in opening start [m]"));
  EXPECT_EQ(vm_spool_opening_start(&metering, 0, 7e6, 3e6, 0, &spool), VM_OK);
  EXPECT_TRUE(IsNearRelative(spool, -(kOverlap_m + 0.1e-3), tolerance, "meter-out opening start [m]"));
  // A flow of 1e-12 m^3/s needs dx = q / (sqrt(dP) x0 dK/dx) = q / (sqrt(dP) x0 (-C4 C6)) more.
  vm_real tiny = 0;
  vm_spool_from_blank_flow(&metering, static_cast<vm_real>(1e-12), 7e6, 3e6, 0, &tiny, 0);
  const double extra = 1e-12 / (std::sqrt(4e6) * kOverlap_m * (-kOverlapC4 * kOverlapC6_per_m));
  EXPECT_TRUE(IsNearRelative(tiny, kOverlap_m + extra, kRealIsDouble ? 1e-10 : 1e-5, "inverse of 1e-12 m^3/s [m]"));
  // A map that passes flow from its lowest opening: that opening (0 for the thesis map).
  metering.meter_in = RuntimeMap(ThesisOrifice());
  EXPECT_EQ(vm_spool_opening_start(&metering, 1, 7e6, 3e6, 0, &spool), VM_OK);
  EXPECT_EQ(spool, 0);
  // No drop across the edge, or no usable input: 0.
  EXPECT_EQ(vm_spool_opening_start(&metering, 0, 7e6, 0, 0, &spool), VM_STATUS_DP_NONPOSITIVE);
  EXPECT_EQ(spool, 0);
  EXPECT_EQ(vm_spool_opening_start(&metering, 1, std::numeric_limits<vm_real>::quiet_NaN(), 0, 0, &spool),
            VM_STATUS_NONFINITE_INPUT);
  EXPECT_EQ(vm_spool_opening_start(0, 1, 7e6, 3e6, 0, &spool), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_spool_opening_start(&metering, 1, 7e6, 3e6, 0, 0), VM_STATUS_INVALID_ARGUMENT);
}

// Reversal lead: while the flow wanted reversal_lead_s ahead has the other sign, the spool is
// commanded to the other edge's opening start (and only then); the flow reported is still the
// one wanted now. A lead of 0 is the controller without it; a negative one is refused.
TEST(FeedforwardControllerTest, ReversalAheadSendsTheSpoolToTheOtherEdgesOpeningStart) {
  vm_feedforward_controller c = ThesisMapController();
  c.metering.meter_in = OverlappedMap();
  c.metering.meter_out = OverlappedMap();
  c.metering.meter_out_bias_m = static_cast<vm_real>(0.1e-3);
  c.reversal_lead_s = static_cast<vm_real>(0.2);
  const double tolerance = 64 * kRealEpsilon;
  vm_feedforward_state state{};
  vm_feedforward_output out{};
  const vm_real up = static_cast<vm_real>(0.2), down = static_cast<vm_real>(-0.1), theta = static_cast<vm_real>(0.1);
  // Extending now, retracting ahead: to the meter-out edge's start, -(x0 + bias).
  const vm_feedforward_input up_then_down = {up, theta, 7e6, 3e6, 0, 0, down};
  vm_feedforward_step(&c, &state, &up_then_down, &out);
  EXPECT_EQ(out.reversing, 1);
  EXPECT_TRUE(IsNearRelative(out.spool_command_m, -(kOverlap_m + 0.1e-3), tolerance, "x_cmd [m]"));
  EXPECT_GT(out.flow_desired_m3_per_s, 0);
  EXPECT_EQ(out.dp_Pa, 4e6);  // the drop of the edge that meters the flow wanted now
  // Retracting now, extending ahead: to the meter-in edge's start, +x0.
  const vm_feedforward_input down_then_up = {down, theta, 7e6, 3e6, 0, 0, up};
  vm_feedforward_step(&c, &state, &down_then_up, &out);
  EXPECT_EQ(out.reversing, 1);
  EXPECT_TRUE(IsNearRelative(out.spool_command_m, kOverlap_m, tolerance, "x_cmd [m]"));
  EXPECT_LT(out.flow_desired_m3_per_s, 0);
  // The same sign ahead: the inverse map of the flow wanted now, as without a lead.
  const vm_feedforward_input steady = {up, theta, 7e6, 3e6, 0, 0, static_cast<vm_real>(0.05)};
  vm_feedforward_step(&c, &state, &steady, &out);
  vm_real expected = 0;
  vm_spool_from_blank_flow(&c.metering, out.flow_desired_m3_per_s, 7e6, 3e6, 0, &expected, 0);
  EXPECT_EQ(out.reversing, 0);
  EXPECT_EQ(out.spool_command_m, expected);
  // A stop now (no flow): spool at null, whatever lies ahead.
  const vm_feedforward_input stop = {0, theta, 7e6, 3e6, 0, 0, down};
  vm_feedforward_step(&c, &state, &stop, &out);
  EXPECT_EQ(out.reversing, 0);
  EXPECT_EQ(out.spool_command_m, 0);
  // No lead: the reversal ahead is ignored.
  c.reversal_lead_s = 0;
  vm_feedforward_step(&c, &state, &up_then_down, &out);
  EXPECT_EQ(out.reversing, 0);
  EXPECT_GT(out.spool_command_m, kOverlap_m);
  // A negative or non-finite lead: refused, zero outputs.
  for (const vm_real bad : {static_cast<vm_real>(-0.1), std::numeric_limits<vm_real>::infinity()}) {
    c.reversal_lead_s = bad;
    EXPECT_EQ(vm_feedforward_step(&c, &state, &up_then_down, &out), VM_STATUS_INVALID_ARGUMENT);
    EXPECT_EQ(out.spool_command_m, 0);
    EXPECT_EQ(out.voltage_V, 0);
    EXPECT_EQ(out.reversing, 0);
  }
}

}  // namespace
}  // namespace valvemap::testing

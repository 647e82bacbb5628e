// Every public function with NaN, infinities, huge, tiny, negative and random inputs: outputs
// are always finite and inside their documented ranges (no NaN out, never a spool beyond its
// travel, never a voltage beyond its limits).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "runtime/runtime.h"
#include "runtime_fixture.h"

namespace valvemap::testing {
namespace {

constexpr std::uint64_t kSeed = 20261212;  // fixed: the same inputs every run
constexpr int kRandomInputs = 20000;

// Special values plus random magnitudes over 600 decades, both signs.
std::vector<vm_real> FuzzValues() {
  const vm_real inf = std::numeric_limits<vm_real>::infinity();
  std::vector<vm_real> values = {0,
                                 -0.0f,
                                 NAN,
                                 inf,
                                 -inf,
                                 std::numeric_limits<vm_real>::max(),
                                 -std::numeric_limits<vm_real>::max(),
                                 std::numeric_limits<vm_real>::min(),
                                 std::numeric_limits<vm_real>::denorm_min(),
                                 static_cast<vm_real>(1e-3),
                                 static_cast<vm_real>(4e-3),
                                 static_cast<vm_real>(3e6),
                                 static_cast<vm_real>(3e-4)};
  std::mt19937_64 random(kSeed);
  std::uniform_real_distribution<double> exponent(-300, 300), sign(-1, 1);
  for (int i = 0; i < kRandomInputs; ++i) {
    values.push_back(static_cast<vm_real>((sign(random) < 0 ? -1 : 1) * std::pow(10.0, exponent(random))));
  }
  return values;
}

TEST(FuzzTest, ValveMapAndInverse) {
  const vm_valve_map map = RuntimeMap(ThesisOrifice());
  const vm_first_order_inverse_params params = {static_cast<vm_real>(1.18e6), static_cast<vm_real>(1e-3)};
  const std::vector<vm_real> values = FuzzValues();
  std::mt19937_64 random(kSeed + 1);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  vm_first_order_inverse_state state = {0};
  for (int i = 0; i < 4 * kRandomInputs; ++i) {
    const vm_real a = values[i < 169 ? i / 13 : pick(random)];
    const vm_real b = values[i < 169 ? i % 13 : pick(random)];
    vm_real q = -1, x = -1, x1 = -1;
    int32_t iterations = -1;
    vm_flow_from_spool(&map, a, b, &q);
    ASSERT_TRUE(std::isfinite(q) && q >= 0) << "flow(" << a << ", " << b << ") = " << q;
    const vm_status status = vm_spool_from_flow(&map, a, b, &x, &iterations);
    ASSERT_TRUE(std::isfinite(x) && x >= map.spool_min_m && x <= map.spool_max_m)
        << "inverse(" << a << ", " << b << ") = " << x;
    ASSERT_LE(iterations, VM_INVERSE_MAX_ITERATIONS);
    ASSERT_EQ(status & VM_STATUS_NOT_CONVERGED, 0) << "inverse(" << a << ", " << b << ")";
    vm_first_order_inverse_step(&map, &params, &state, a, b, &x1);
    ASSERT_TRUE(std::isfinite(x1) && x1 >= map.spool_min_m && x1 <= map.spool_max_m);
  }
}

TEST(FuzzTest, ControllerZoneMeteringKinematics) {
  const ModifiedOrifice model = ThesisOrifice();
  vm_feedforward_controller c{};
  c.arm = RuntimeArm(TestArmGeometry(), kTestPistonArea_m2);
  c.metering.meter_in = RuntimeMap(model);
  c.metering.meter_out = RuntimeMap(model);
  c.metering.meter_out_bias_m = static_cast<vm_real>(0.1e-3);
  c.zone.rect_dp_max_Pa = 1e7;
  c.zone.rect_q_max_m3_per_s = static_cast<vm_real>(1e-3);
  c.spool.a[0][0] = static_cast<vm_real>(0.9);
  c.spool.b[0] = static_cast<vm_real>(0.1);
  c.spool.c[0] = 1;
  c.spool.proportional_V_per_m = 1e4;
  c.spool.integral_V_per_m_s = 1e5;
  c.spool.period_s = static_cast<vm_real>(1e-3);
  c.spool.voltage_min_V = -3;
  c.spool.voltage_max_V = 3;
  c.spool.command_limit_m = static_cast<vm_real>(4e-3);
  c.reversal_lead_s = static_cast<vm_real>(0.2);  // the reversal path too
  const std::vector<vm_real> values = FuzzValues();
  std::mt19937_64 random(kSeed + 2);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  vm_feedforward_state state{};
  for (int i = 0; i < 2 * kRandomInputs; ++i) {
    const vm_feedforward_input in = {values[pick(random)], values[pick(random)], values[pick(random)],
                                     values[pick(random)], values[pick(random)], values[pick(random)],
                                     values[pick(random)]};
    vm_feedforward_output out{};
    vm_feedforward_step(&c, &state, &in, &out);
    ASSERT_TRUE(std::isfinite(out.voltage_V) && out.voltage_V >= -3 && out.voltage_V <= 3);
    ASSERT_TRUE(std::isfinite(out.spool_command_m) && std::abs(out.spool_command_m) <= c.spool.command_limit_m);
    ASSERT_TRUE(std::isfinite(out.flow_desired_m3_per_s) && std::isfinite(out.dp_Pa) &&
                std::isfinite(out.actuator_velocity_m_per_s));
    ASSERT_TRUE(std::isfinite(state.spool.z[0]) && std::isfinite(state.spool.z[1]) &&
                std::isfinite(state.spool.integral_V));
    vm_real length = -1;
    vm_actuator_length_from_angle(&c.arm, in.theta_rad, &length);
    ASSERT_TRUE(std::isfinite(length) && length > 0);
    ASSERT_GE(vm_in_zone(&c.zone, in.supply_Pa, in.blank_Pa), 0);
  }
  // NULL everywhere: no crash, safe outputs.
  vm_real value = -1;
  EXPECT_EQ(vm_flow_from_spool(0, 1, 1, &value), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(value, 0);
  EXPECT_EQ(vm_flow_from_spool(&c.metering.meter_in, 1, 1, 0), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_spool_controller_step(0, 0, 0, 0, 0, 0), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_feedforward_step(0, 0, 0, 0), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_in_zone(0, 0, 0), 0);
  EXPECT_EQ(vm_actuator_length_from_angle(0, 0, &value), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(value, 0);
}

}  // namespace
}  // namespace valvemap::testing

// vm_map_update (runtime/map_update.h): recursive least squares on C1, C2, C4, C5 of eq 3.8,
// against the truth it adapts to and against the batch least-squares solution of the same points.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "runtime/runtime.h"
#include "runtime_fixture.h"

namespace valvemap::testing {
namespace {

constexpr std::uint64_t kSeed = 20261217;  // fixed: the same stream every run
constexpr int kAdapted[4] = {0, 1, 3, 4};

vm_map_update_config Config(double forgetting, double bound) {
  return {static_cast<vm_real>(forgetting), static_cast<vm_real>(bound), 10, 1000, 0};
}

// The law the stream comes from: the thesis's coefficients with exponents of -3000 /m, so that
// every term carries flow over 0.2..1.5 mm. (With the thesis's own -11598 /m the C2 term is
// under 1 % of the flow wherever the flow is in the domain: 1 % noise does not determine C2.)
ModifiedOrifice Truth() {
  ModifiedOrifice law = ThesisOrifice();
  law.c[2] = -3000.0;
  law.c[5] = -3000.0;
  law.domain.x_max_m = 1.5e-3;
  law.domain.q_max_m3_per_s = 5e-3;  // the whole rectangle: 0.2..10 MPa at 0.2..1.5 mm
  return law;
}

// The truth's map with C1, C2, C4, C5 scaled by `factor`.
vm_valve_map ScaledMap(const double factor[4]) {
  const ModifiedOrifice truth = Truth();
  vm_valve_map map = RuntimeMap(truth);
  for (int i = 0; i < 4; ++i)
    map.c[kAdapted[i]] = static_cast<vm_real>(truth.c[static_cast<std::size_t>(kAdapted[i])] * factor[i]);
  return map;
}

// Flow of the truth (the thesis's map, in double) at a random in-domain point, with relative noise.
struct Point {
  double x_m, dp_Pa, q_m3_per_s;
};
// In-zone points: openings and drops drawn over the domain until the flow is inside it too.
Point Measure(std::mt19937_64& random, double noise_rel) {
  const ModifiedOrifice truth = Truth();
  std::uniform_real_distribution<double> x(truth.domain.x_min_m, truth.domain.x_max_m),
      dp(truth.domain.dp_min_Pa, truth.domain.dp_max_Pa);
  std::normal_distribution<double> noise(0.0, noise_rel);
  for (;;) {
    Point p{x(random), dp(random), 0.0};
    const double q = truth.Flow(p.x_m, p.dp_Pa);
    if (q > 0.95 * truth.domain.q_max_m3_per_s) continue;
    p.q_m3_per_s = q * (1.0 + noise(random));
    return p;
  }
}

// From a map 10 % off in every adapted coefficient, 1 % noise: each coefficient within 2 % of
// the truth after 4000 in-domain points (forgetting 0.999: a memory of ~1000 points).
TEST(MapUpdateTest, ConvergesToTheTrueCoefficientsFromATenPercentOffset) {
  const double offset[4] = {1.1, 1.1, 1.1, 1.1};
  const vm_valve_map exported = ScaledMap(offset);
  const vm_map_update_config config = Config(0.999, 0.2);
  vm_map_update_state state;
  ASSERT_EQ(vm_map_update_init(&state, &exported, &config), VM_OK);
  std::mt19937_64 random(kSeed);
  int updated = 0;
  for (int n = 0; n < 4000; ++n) {
    const Point p = Measure(random, 0.01);
    const vm_status status = vm_map_update_step(&state, nullptr, static_cast<vm_real>(p.x_m),
                                                static_cast<vm_real>(p.dp_Pa), static_cast<vm_real>(p.q_m3_per_s), 1);
    if ((status & (VM_STATUS_NOT_UPDATED | VM_STATUS_MAP_HELD)) == 0) ++updated;
  }
  EXPECT_GT(updated, 3900);  // every point is in the domain; a few candidates may be held
  const vm_valve_map* adapted = vm_map_update_map(&state);
  for (int i = 0; i < 4; ++i) {
    const double truth = Truth().c[static_cast<std::size_t>(kAdapted[i])];
    EXPECT_NEAR(static_cast<double>(adapted->c[kAdapted[i]]) / truth, 1.0, 0.02) << "C" << kAdapted[i] + 1;
  }
  EXPECT_EQ(adapted->c[2], exported.c[2]);  // the exponents stay as exported
  EXPECT_EQ(adapted->c[5], exported.c[5]);
}

// The common drift (config.common_drift): a flow law 10 % weaker seen at ONE operating point
// (1 mm, 5 MPa, noise-free) is learnt as a common gain, so the adapted map holds at every other
// point of the domain: each ratio within 1 % of 0.9 and the flow on a 6 x 6 grid within 1 % of
// 0.9 x the truth, after 3000 points (the common gain's time constant there is about
// 1 / (sqrt(1e-4) Q / q_scale) = 500 updates for Q / q_scale = 0.2).
TEST(MapUpdateTest, ACommonDriftLearntAtOnePointHoldsEverywhere) {
  const double one[4] = {1.0, 1.0, 1.0, 1.0};
  const vm_valve_map exported = ScaledMap(one);
  const vm_map_update_config config = {1, static_cast<vm_real>(0.2), static_cast<vm_real>(1e-4), 1,
                                       static_cast<vm_real>(1e-4)};
  vm_map_update_state state;
  ASSERT_EQ(vm_map_update_init(&state, &exported, &config), VM_OK);
  const ModifiedOrifice truth = Truth();
  constexpr double kGain = 0.9;
  for (int n = 0; n < 3000; ++n) {
    vm_map_update_step(&state, nullptr, static_cast<vm_real>(1e-3), static_cast<vm_real>(5e6),
                       static_cast<vm_real>(kGain * truth.Flow(1e-3, 5e6)), 1);
  }
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(state.theta[i], kGain, 0.01) << "ratio " << i;
  const vm_valve_map* adapted = vm_map_update_map(&state);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double x = truth.domain.x_min_m + (truth.domain.x_max_m - truth.domain.x_min_m) * i / 5.0;
      const double dp = truth.domain.dp_min_Pa + (truth.domain.dp_max_Pa - truth.domain.dp_min_Pa) * j / 5.0;
      vm_real q = 0;
      vm_flow_from_spool(adapted, static_cast<vm_real>(x), static_cast<vm_real>(dp), &q);
      EXPECT_NEAR(static_cast<double>(q) / (kGain * truth.Flow(x, dp)), 1.0, 0.01) << x << " m, " << dp << " Pa";
    }
  }
}

// Without forgetting and inside the bounds, RLS is exactly the regularised batch solution
//   theta = (Phi' Phi + P0^-1)^-1 (Phi' y + P0^-1 theta0),  theta0 = 1,
// on the regressors of runtime/map_update.h: 1e-9 in double (float: its round-off, 1e-2).
TEST(MapUpdateTest, EqualsTheBatchLeastSquaresSolution) {
  const double offset[4] = {1.05, 0.95, 1.05, 0.95};
  const vm_valve_map exported = ScaledMap(offset);
  const vm_map_update_config config = Config(1.0, 0.9);
  vm_map_update_state state;
  ASSERT_EQ(vm_map_update_init(&state, &exported, &config), VM_OK);
  std::mt19937_64 random(kSeed + 1);
  Eigen::Matrix4d normal = Eigen::Matrix4d::Identity() / static_cast<double>(config.covariance_initial);
  Eigen::Vector4d right = Eigen::Vector4d::Ones() / static_cast<double>(config.covariance_initial);
  const double q_scale = static_cast<double>(exported.domain.q_max_m3_per_s);
  for (int n = 0; n < 300; ++n) {
    const Point p = Measure(random, 0.01);
    const vm_status status = vm_map_update_step(&state, nullptr, static_cast<vm_real>(p.x_m),
                                                static_cast<vm_real>(p.dp_Pa), static_cast<vm_real>(p.q_m3_per_s), 1);
    if (status != VM_OK) continue;  // not used (above the domain's flow): not in the batch either
    const double c[6] = {static_cast<double>(exported.c[0]), static_cast<double>(exported.c[1]),
                         static_cast<double>(exported.c[2]), static_cast<double>(exported.c[3]),
                         static_cast<double>(exported.c[4]), static_cast<double>(exported.c[5])};
    const double x = static_cast<double>(static_cast<vm_real>(p.x_m));
    const double dp = static_cast<double>(static_cast<vm_real>(p.dp_Pa));
    Eigen::Vector4d phi(c[0] * x * dp * std::sqrt(dp), c[1] * x * std::exp(c[2] * x) * dp * std::sqrt(dp),
                        c[3] * x * std::sqrt(dp), c[4] * x * std::exp(c[5] * x) * std::sqrt(dp));
    phi /= q_scale;
    normal += phi * phi.transpose();
    right += phi * (static_cast<double>(static_cast<vm_real>(p.q_m3_per_s)) / q_scale);
  }
  const Eigen::Vector4d batch = normal.ldlt().solve(right);
  const double tolerance = kRealIsDouble ? 1e-9 : 1e-2;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(static_cast<double>(state.theta[i]), batch[i], tolerance * std::abs(batch[i])) << i;
  }
}

// A fuzzed stream (NaN, inf, huge, negative, random) never takes a coefficient beyond its bound,
// never leaves a non-finite or non-increasing map, and never updates from a bad value.
TEST(MapUpdateTest, AFuzzedStreamNeverLeavesTheBounds) {
  const double one[4] = {1.0, 1.0, 1.0, 1.0};
  const vm_valve_map exported = ScaledMap(one);
  const vm_map_update_config config = Config(0.98, 0.2);
  vm_map_update_state state;
  ASSERT_EQ(vm_map_update_init(&state, &exported, &config), VM_OK);
  std::mt19937_64 random(kSeed + 2);
  const vm_real inf = std::numeric_limits<vm_real>::infinity();
  const vm_real special[] = {
      NAN, inf, -inf, 0, -1, std::numeric_limits<vm_real>::max(), std::numeric_limits<vm_real>::denorm_min()};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int held = 0;
  for (int n = 0; n < 50000; ++n) {
    const auto pick = [&](double lo, double hi) {
      return unit(random) < 0.05 ? special[random() % 7] : static_cast<vm_real>(lo + (hi - lo) * unit(random));
    };
    const vm_real x = pick(0.0, 5e-3), dp = pick(0.0, 1e7), q = pick(-1e-4, 8e-4);  // flows anywhere: adversarial
    const vm_status status = vm_map_update_step(&state, nullptr, x, dp, q, static_cast<int32_t>(random() % 2));
    if (!std::isfinite(x) || !std::isfinite(dp) || !std::isfinite(q)) {
      ASSERT_NE(status & VM_STATUS_NOT_UPDATED, 0) << n;
    }
    if (status & VM_STATUS_MAP_HELD) ++held;
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(state.theta[i], 1 - config.bound) << n;
      ASSERT_LE(state.theta[i], 1 + config.bound) << n;
    }
    const vm_valve_map* map = vm_map_update_map(&state);
    ASSERT_EQ(vm_valve_map_check(map), VM_OK) << n;
    double trace = 0;
    for (int i = 0; i < 4; ++i) trace += static_cast<double>(state.p[i][i]);
    ASSERT_LE(trace, static_cast<double>(config.covariance_max) * (1 + 1e-5)) << n;
  }
  // The adapted map still rises over the spool's travel at both ends of the pressure range.
  const vm_valve_map* map = vm_map_update_map(&state);
  for (const vm_real dp : {exported.domain.dp_min_Pa, exported.domain.dp_max_Pa}) {
    vm_real previous = -1;
    for (int k = 0; k < VM_MAP_UPDATE_GRID; ++k) {
      vm_real q = 0;
      vm_flow_from_spool(map, state.grid_x_m[k], dp, &q);
      EXPECT_GE(q, previous) << k;
      previous = q;
    }
  }
  EXPECT_GE(held + static_cast<int>(state.updates), 1);
}

// Only steady, in-domain, in-zone points update; bad configurations are refused.
TEST(MapUpdateTest, GatesAndInvalidArguments) {
  const double one[4] = {1.0, 1.0, 1.0, 1.0};
  const vm_valve_map exported = ScaledMap(one);
  vm_map_update_state state;
  vm_map_update_config config = Config(0.999, 0.2);
  ASSERT_EQ(vm_map_update_init(&state, &exported, &config), VM_OK);
  EXPECT_EQ(vm_map_update_step(&state, nullptr, static_cast<vm_real>(1e-3), static_cast<vm_real>(5e6),
                               static_cast<vm_real>(2e-4), 0),
            VM_STATUS_NOT_UPDATED);
  EXPECT_EQ(vm_map_update_step(&state, nullptr, static_cast<vm_real>(0.1e-3), static_cast<vm_real>(5e6),
                               static_cast<vm_real>(2e-4), 1),
            VM_STATUS_NOT_UPDATED | VM_STATUS_OUT_OF_ZONE);
  vm_zone zone{};
  zone.rect_dp_min_Pa = static_cast<vm_real>(1e6);
  zone.rect_dp_max_Pa = static_cast<vm_real>(2e6);
  zone.rect_q_min_m3_per_s = 0;
  zone.rect_q_max_m3_per_s = static_cast<vm_real>(1e-3);
  EXPECT_EQ(vm_map_update_step(&state, &zone, static_cast<vm_real>(1e-3), static_cast<vm_real>(5e6),
                               static_cast<vm_real>(2e-4), 1),
            VM_STATUS_NOT_UPDATED | VM_STATUS_OUT_OF_ZONE);
  EXPECT_EQ(vm_map_update_step(&state, nullptr, NAN, static_cast<vm_real>(5e6), static_cast<vm_real>(2e-4), 1),
            VM_STATUS_NOT_UPDATED | VM_STATUS_NONFINITE_INPUT);
  EXPECT_EQ(state.updates, 0u);
  EXPECT_EQ(vm_map_update_init(nullptr, &exported, &config), VM_STATUS_INVALID_ARGUMENT);
  config.forgetting = 0;
  EXPECT_EQ(vm_map_update_init(&state, &exported, &config), VM_STATUS_INVALID_ARGUMENT);
  config = Config(0.999, 1.0);
  EXPECT_EQ(vm_map_update_init(&state, &exported, &config), VM_STATUS_INVALID_ARGUMENT);
  config = Config(0.999, 0.2);
  config.covariance_max = 3 * config.covariance_initial;
  EXPECT_EQ(vm_map_update_init(&state, &exported, &config), VM_STATUS_INVALID_ARGUMENT);
  config = Config(0.999, 0.2);
  config.common_drift = -1e-6;
  EXPECT_EQ(vm_map_update_init(&state, &exported, &config), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_map_update_step(nullptr, nullptr, 0, 0, 0, 1), VM_STATUS_INVALID_ARGUMENT);
  EXPECT_EQ(vm_map_update_map(nullptr), nullptr);
}

}  // namespace
}  // namespace valvemap::testing

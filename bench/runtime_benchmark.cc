// The C runtime's per-call costs (the controller-export acceptance: inverse map < 100 ns, MRC step < 20 ns) and, beside
// them, the thesis's first-order inverse: how many control periods it needs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "design/controller_design.h"
#include "runtime/runtime.h"
#include "runtime/test/runtime_fixture.h"

namespace valvemap {
namespace {

constexpr int kPoints = 1024;  // operating points cycled through, spread over the domain

struct OperatingPoint {
  vm_real q_m3_per_s, dp_Pa, x_m;
};

std::vector<OperatingPoint> DomainPoints(const ModifiedOrifice& model) {
  std::vector<OperatingPoint> points;
  const OrificeDomain& d = model.domain;
  for (int i = 0; i < kPoints; ++i) {
    // A low-discrepancy (golden ratio) walk over the rectangle.
    const double u = std::fmod(i * 0.6180339887498949, 1.0), v = std::fmod(i * 0.7548776662466927, 1.0);
    const double x = d.x_min_m + u * (d.x_max_m - d.x_min_m), dp = d.dp_min_Pa + v * (d.dp_max_Pa - d.dp_min_Pa);
    points.push_back({model.Flow<double>(x, dp), dp, x});
  }
  return points;
}

// The thesis map in the runtime and the points it is evaluated at.
struct MapSetup {
  ModifiedOrifice model = testing::ThesisOrifice();
  vm_valve_map map = testing::RuntimeMap(model);
  std::vector<OperatingPoint> points = DomainPoints(model);
};

void BM_InverseMap(benchmark::State& state) {
  const MapSetup setup;
  std::size_t i = 0;
  for (auto _ : state) {
    const OperatingPoint& p = setup.points[i++ % kPoints];
    vm_real x;
    benchmark::DoNotOptimize(vm_spool_from_flow(&setup.map, p.q_m3_per_s, p.dp_Pa, &x, nullptr));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_InverseMap);

void BM_FlowMap(benchmark::State& state) {
  const MapSetup setup;
  std::size_t i = 0;
  for (auto _ : state) {
    const OperatingPoint& p = setup.points[i++ % kPoints];
    vm_real q;
    benchmark::DoNotOptimize(vm_flow_from_spool(&setup.map, p.x_m, p.dp_Pa, &q));
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_FlowMap);

// One accepted recursive-least-squares update of C1, C2, C4, C5 (runtime/map_update.h),
// monotonicity check included: the flows at the domain points, 1 % high or low in turn, with the
// domain's flow bound opened so that every point is used.
void BM_MapUpdateStep(benchmark::State& state) {
  MapSetup setup;
  setup.map.domain.q_max_m3_per_s = 1;
  const vm_map_update_config config = {static_cast<vm_real>(0.999), static_cast<vm_real>(0.2), 10, 1000};
  vm_map_update_state adapting;
  if (vm_map_update_init(&adapting, &setup.map, &config) != VM_OK) state.SkipWithError("init");
  std::size_t i = 0;
  for (auto _ : state) {
    const OperatingPoint& p = setup.points[i % kPoints];
    const vm_real q = p.q_m3_per_s * static_cast<vm_real>(i % 2 == 0 ? 1.01 : 0.99);
    ++i;
    benchmark::DoNotOptimize(vm_map_update_step(&adapting, nullptr, p.x_m, p.dp_Pa, q, 1));
  }
  state.counters["accepted"] = static_cast<double>(adapting.updates);
}
BENCHMARK(BM_MapUpdateStep);

// The thesis's reference model (Sec. 2.3) and spool loop, designed as `sysid design` does.
vm_spool_controller ThesisSpoolController() {
  const std::vector<double> denominator(std::begin(thesis::kCornerDenominator), std::end(thesis::kCornerDenominator));
  ControllerDesignOptions options;
  options.reference_plant_gain = thesis::kReferencePlantGain;
  options.loop_gain_V_per_m = thesis::kReferenceLoopGain_V_per_m;
  options.integrator = true;
  const ControllerDesign design = *DesignController({{"high", {{thesis::kHighCornerGain_m_per_V_s3}, denominator}},
                                                     {"low", {{thesis::kLowCornerGain_m_per_V_s3}, denominator}}},
                                                    options);
  vm_spool_controller c{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) c.a[i][j] = design.discrete.phi(i, j);
    c.b[i] = design.discrete.gamma_late(i);
    c.c[i] = design.discrete.c(i);
  }
  c.proportional_V_per_m = design.spool_gain_V_per_m;
  c.integral_V_per_m_s = design.spool_integral_V_per_m_s;
  c.period_s = options.period_s;
  c.voltage_min_V = -options.voltage_limit_V;
  c.voltage_max_V = options.voltage_limit_V;
  c.command_limit_m = thesis::kSpoolSaturation_m;
  return c;
}

void BM_SpoolControllerStep(benchmark::State& state) {
  const vm_spool_controller c = ThesisSpoolController();
  vm_spool_controller_state s{};
  vm_real measured = 0;
  for (auto _ : state) {
    vm_real voltage, reference;
    benchmark::DoNotOptimize(vm_spool_controller_step(&c, &s, 1e-3, measured, &voltage, &reference));
    measured = reference * 0.99;  // a spool that follows
    benchmark::DoNotOptimize(voltage);
  }
}
BENCHMARK(BM_SpoolControllerStep);

// Periods the first-order solver needs to come within 5 % (the thesis's criterion, Sec. 5.3)
// at the thesis's low-K and high-K points, with the exported (deadbeat at K_max) gain and with
// the thesis's K_s = 1.18e6 (0 = never: unstable on this map, K_s dT K > 2). Reported as
// counters; the time is that of one step.
int PeriodsToFivePercent(const vm_valve_map& map, double gain, double q, double dp) {
  const vm_first_order_inverse_params params = {gain, thesis::kControlPeriod_s};
  vm_real solution = 0;
  vm_spool_from_flow(&map, q, dp, &solution, nullptr);
  vm_first_order_inverse_state s = {map.spool_min_m};
  for (int k = 1; k <= 1000; ++k) {
    vm_real x;
    vm_first_order_inverse_step(&map, &params, &s, q, dp, &x);
    if (std::abs(x - solution) <= 0.05 * solution) return k;
  }
  return 0;
}

void BM_FirstOrderInverseStep(benchmark::State& state) {
  const ModifiedOrifice model = testing::ThesisOrifice();
  const vm_valve_map map = testing::RuntimeMap(model);
  const auto& c = model.c;
  const double k_max = (c[0] + c[1]) * model.domain.dp_max_Pa + c[3] + c[4];
  const double deadbeat = 1.0 / (thesis::kControlPeriod_s * k_max);
  const vm_first_order_inverse_params params = {deadbeat, thesis::kControlPeriod_s};
  vm_first_order_inverse_state s = {0};
  for (auto _ : state) {
    vm_real x;
    benchmark::DoNotOptimize(vm_first_order_inverse_step(&map, &params, &s, thesis::kFirstOrderLowKFlow_m3_per_s,
                                                         thesis::kFirstOrderLowKDrop_Pa, &x));
    benchmark::DoNotOptimize(x);
  }
  state.counters["low_K_periods"] =
      PeriodsToFivePercent(map, deadbeat, thesis::kFirstOrderLowKFlow_m3_per_s, thesis::kFirstOrderLowKDrop_Pa);
  state.counters["high_K_periods"] =
      PeriodsToFivePercent(map, deadbeat, thesis::kFirstOrderHighKFlow_m3_per_s, thesis::kFirstOrderHighKDrop_Pa);
  state.counters["thesis_gain_low_K_periods"] = PeriodsToFivePercent(
      map, thesis::kFirstOrderSolverGain, thesis::kFirstOrderLowKFlow_m3_per_s, thesis::kFirstOrderLowKDrop_Pa);
}
BENCHMARK(BM_FirstOrderInverseStep);

}  // namespace
}  // namespace valvemap

BENCHMARK_MAIN();

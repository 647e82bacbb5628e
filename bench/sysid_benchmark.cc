// The sysid speed goal: fitting a 100 s, 1 kHz main-stage step record (1e5 samples) takes under
// 0.2 s. The record: the thesis's main stage (eq 2.35) driven by a 30 kPa step of measured
// activation pressure, 2 um LVDT noise (fixed seed); m and k fixed, beta fitted, as in the
// thesis. A second case fits through the primary stage (third-order plant, eq 2.36).
#include <benchmark/benchmark.h>

#include <random>

#include "stage/lti_simulation.h"
#include "stage/main_step_fit.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"

namespace valvemap {
namespace {

StageRecord MainStepRecord(const TransferFunction& g, double step) {
  const double ts = 1e-3;
  std::vector<double> input(100000, 0.0);
  std::fill(input.begin() + 1000, input.end(), step);
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0.0, 2e-6);
  StageRecord record;
  record.name = "bench";
  record.ts_s = ts;
  record.input = input;
  record.output = SimulateResponse(g, input, ts);
  for (double& x : record.output) x += noise(random);
  record.supply_Pa = 4.48e6;
  return record;
}

MainStepOptions ThesisOptions() {
  MainStepOptions options;
  options.fixed = {{"m_kg", thesis::kSpoolMass_kg}, {"k_N_per_m", thesis::kSpringRate_N_per_m}};
  options.pilot_area_m2 = thesis::kPilotArea_m2;
  return options;
}

void BM_FitMainStepPressureInput(benchmark::State& state) {
  const std::vector<StageRecord> runs{MainStepRecord(ThesisMainStage().PositionFromPressure(), 3e4)};
  const MainStepOptions options = ThesisOptions();
  for (auto _ : state) {
    Expected<MainStepFit> fit = FitMainStep(runs, options);
    benchmark::DoNotOptimize(fit);
    if (!fit || !fit->fit.converged) state.SkipWithError("fit failed");
  }
}
BENCHMARK(BM_FitMainStepPressureInput)->Unit(benchmark::kMillisecond);

void BM_FitMainStepVoltageInput(benchmark::State& state) {
  const ValvePlant plant{ThesisPrimaryStage(), ThesisMainStage()};
  const std::vector<StageRecord> runs{MainStepRecord(plant.PositionFromVoltage(4.48e6, 0.3), 0.5)};
  MainStepOptions options = ThesisOptions();
  options.primary = ThesisPrimaryStage();
  for (auto _ : state) {
    Expected<MainStepFit> fit = FitMainStep(runs, options);
    benchmark::DoNotOptimize(fit);
    if (!fit || !fit->fit.converged) state.SkipWithError("fit failed");
  }
}
BENCHMARK(BM_FitMainStepVoltageInput)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

BENCHMARK_MAIN();

// valvesim speed: a 60 s main-stage step at the 1 kHz control rate (the virtual-rig acceptance: well under 1 s),
// in-process (SimulateMainStep, recording at 1 kHz too), and the cylinder circuit for scale.
#include <benchmark/benchmark.h>

#include "sim/procedures.h"

namespace {

void BM_MainStep60sAt1kHz(benchmark::State& state) {
  valvemap::sim::MainStepOptions options;
  options.temperature_degC = {30.2};
  options.duration_s = 60.0;
  options.sample_rate_Hz = 1000.0;
  const valvemap::sim::SimulationSetup setup;
  for (auto _ : state) {
    auto runs = valvemap::sim::SimulateMainStep(setup, options);
    benchmark::DoNotOptimize(runs);
  }
  state.SetLabel("60 s simulated, 60001 samples");
}
BENCHMARK(BM_MainStep60sAt1kHz)->Unit(benchmark::kMillisecond);

void BM_Sinusoid10s(benchmark::State& state) {
  valvemap::sim::SinusoidOptions options;
  options.frequency_Hz = {0.16};
  options.supply_Pa = {4.13e6};
  options.duration_s = 10.0;
  const valvemap::sim::SimulationSetup setup;
  for (auto _ : state) {
    auto runs = valvemap::sim::SimulateSinusoid(setup, options);
    benchmark::DoNotOptimize(runs);
  }
  state.SetLabel("10 s of valve + hoses + cylinder + arm, 10 substeps per ms");
}
BENCHMARK(BM_Sinusoid10s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// valvemap fit --samples in-process (the performance table of the map fit): 1e3..1e6 samples of the
// thesis large-flow law (orifice/test/synthetic_flow.h), 2 % multiplicative noise, full
// x-by-dP grid, all six coefficients identifiable. One thread. The whole fit is timed: starts,
// simplex, Ceres, identifiability, covariance, band and every baseline.
//   scripts/bench   or   build/bench/orifice_fit_benchmark --benchmark_filter=Fit
// The whole-process figure uses the same samples as a CSV file a rig writes (x mm, dP MPa,
// Q L/min, 6 significant digits; 1e6 rows = 16 MB):
//   build/bench/orifice_fit_benchmark --write-samples-csv big.csv 1000000
//   /usr/bin/time build/apps/valvemap fit big.csv --samples
// and with the spool moving continuously (every x reading distinct, MakeContinuousSamples):
//   build/bench/orifice_fit_benchmark --write-continuous-csv moving.csv 1000000
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <string_view>

#include "log/csv_reader.h"
#include "log/csv_writer.h"
#include "orifice/orifice_bootstrap.h"
#include "orifice/orifice_fit.h"
#include "orifice/test/synthetic_flow.h"

namespace valvemap {
namespace {

testing::SyntheticFlowOptions BenchmarkCase() {
  testing::SyntheticFlowOptions o;
  o.noise_rel = 0.02;  // the map fit's benchmark case
  o.spike_probability = 0.0;
  return o;
}

void BM_FitSamples(benchmark::State& state) {
  const FlowPoints points = testing::MakeSyntheticSamples(BenchmarkCase(), static_cast<std::size_t>(state.range(0)));
  const OrificeFitOptions options;
  for (auto _ : state) {
    auto fit = FitModifiedOrifice(points, options);
    if (!fit || !fit->summary.IsSolutionUsable()) state.SkipWithError("fit did not converge");
    benchmark::DoNotOptimize(fit);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FitSamples)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

// The same with every x reading distinct (the spool moving continuously), 1e6 samples, on
// range(1) threads for the passes over the points (the same fit on any count).
void BM_FitContinuousSamples(benchmark::State& state) {
  const FlowPoints points = testing::MakeContinuousSamples(BenchmarkCase(), static_cast<std::size_t>(state.range(0)));
  OrificeFitOptions options;
  options.threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) {
    auto fit = FitModifiedOrifice(points, options);
    if (!fit || !fit->summary.IsSolutionUsable()) state.SkipWithError("fit did not converge");
    benchmark::DoNotOptimize(fit);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FitContinuousSamples)
    ->ArgsProduct({{1000000}, {1, 2}})
    ->ArgNames({"", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// valvemap fit --bootstrap 200 on the synthetic grid read twice (252 samples, as
// lib/orifice/test/orifice_bootstrap_test.cc): 200 simulated data sets, each refitted.
void BM_Bootstrap200(benchmark::State& state) {
  testing::SyntheticFlowOptions o = BenchmarkCase();
  const FlowPoints points = testing::MakeSyntheticSamples(o, 2 * o.x_m.size() * o.dp_Pa.size());
  const OrificeFitOptions options;
  const auto fit = FitModifiedOrifice(points, options);
  if (!fit || !fit->summary.IsSolutionUsable()) {
    state.SkipWithError("fit did not converge");
    return;
  }
  for (auto _ : state) {
    auto bootstrap = BootstrapModifiedOrifice(points, options, *fit, {200, 1});
    if (!bootstrap || !bootstrap->valid) state.SkipWithError("bootstrap failed");
    benchmark::DoNotOptimize(bootstrap);
  }
}
BENCHMARK(BM_Bootstrap200)->Unit(benchmark::kMillisecond);

// The same through CSV text: parse (lib/log), points, fit. 1e6 rows = 10 s holds at 5 kHz.
void BM_ParseAndFitSamples(benchmark::State& state) {
  const double rate_Hz = static_cast<double>(state.range(0)) / (10.0 * 14 * 9);
  const std::string text = testing::MakeSyntheticRecording(BenchmarkCase(), 10.0, rate_Hz);
  FlowPointOptions point_options;
  point_options.samples = true;
  for (auto _ : state) {
    std::vector<std::string> warnings;
    auto recording = ParseRecording(text, "bench.csv", ReadOptions{}, &warnings);
    FlowPoints points;
    auto source = AppendFlowPoints(*recording, point_options, &points, &warnings);
    auto fit = FitModifiedOrifice(points, OrificeFitOptions{});
    if (!source || !fit || !fit->summary.IsSolutionUsable()) state.SkipWithError("fit failed");
    benchmark::DoNotOptimize(fit);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ParseAndFitSamples)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

int main(int argc, char** argv) {
  const std::string_view mode = argc == 4 ? argv[1] : "";
  if (mode == "--write-samples-csv" || mode == "--write-continuous-csv") {
    const std::size_t n = static_cast<std::size_t>(std::stoull(argv[3]));
    const valvemap::FlowPoints points = mode == "--write-samples-csv"
                                            ? valvemap::testing::MakeSyntheticSamples(valvemap::BenchmarkCase(), n)
                                            : valvemap::testing::MakeContinuousSamples(valvemap::BenchmarkCase(), n);
    constexpr int kRigDigits = 6;
    const auto written = valvemap::WriteRecording(argv[2], {},
                                                  {{"x", "mm", points.x_m, kRigDigits},
                                                   {"dp", "MPa", points.dp_Pa, kRigDigits},
                                                   {"q", "L/min", points.q_m3_per_s, kRigDigits}});
    if (!written) std::fprintf(stderr, "%s\n", written.error().message.c_str());
    return written ? 0 : 3;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

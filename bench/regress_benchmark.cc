// valvemap regress throughput (the closed-loop and regression acceptance): the bundled manifest's seven pipeline cases
// (fit, zone, sysid static / primary step / main step, valve plant + design, export + golden; 22 tool runs) with --jobs
// 1 and --jobs 2. The tools run as child processes, so the figure is wall time (UseRealTime): on 2 cores --jobs 2
// should take clearly less than --jobs 1.
#include <benchmark/benchmark.h>

#include <sstream>
#include <string>

#include "regress/regression.h"

namespace valvemap::regress {
namespace {

const Manifest& BundledManifest() {
  static const Manifest manifest = [] {
    Expected<Manifest> m = ReadManifest(std::string(VALVEMAP_SOURCE_DIR) + "/data/regress.toml");
    VALVEMAP_CHECK(m.has_value());
    return *m;
  }();
  return manifest;
}

void BM_RegressPipelineCases(benchmark::State& state) {
  RegressionOptions options;
  options.tools_dir = VALVEMAP_TOOLS_DIR;
  options.jobs = static_cast<int>(state.range(0));
  options.cases = {"fit",          "zone",         "sysid-static", "sysid-primary-step", "sysid-main-step",
                   "valve-design", "export-golden"};
  int failed = 0;
  for (auto _ : state) {
    std::ostringstream progress;
    Expected<RegressionResult> run = RunRegression(BundledManifest(), options, progress);
    VALVEMAP_CHECK(run.has_value());
    failed += run->failed();
  }
  state.counters["failed_cases"] = failed;
  state.counters["cases"] = static_cast<double>(options.cases.size());
}
BENCHMARK(BM_RegressPipelineCases)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("jobs")
    ->UseRealTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(3);

}  // namespace
}  // namespace valvemap::regress

BENCHMARK_MAIN();

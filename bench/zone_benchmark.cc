// Zone mapping speed (the zone acceptance): 1,000,000 samples must map in under 1 s. The samples are ten
// static runs of 100,000 samples each (spool held, pressure drop swept 0.5..6 MPa) from a model
// that is exact below 3 MPa and 25 % low above, 1 % seeded meter noise: every sample is binned,
// every cell gets its mean and 95th percentile, the mask is cleaned, traced and boxed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "orifice/flow_metrics.h"
#include "zone/zone_map.h"

namespace valvemap {
namespace {

constexpr std::size_t kSamples = 1'000'000;
constexpr std::size_t kRuns = 10;

struct Samples {
  std::vector<double> dp, q, rsre;
};

const Samples& MillionSamples() {
  static const Samples samples = [] {
    Samples s;
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.01);
    const std::size_t per_run = kSamples / kRuns;
    for (std::size_t run = 0; run < kRuns; ++run) {
      const double x = 0.8e-3 + 0.2e-3 * static_cast<double>(run);  // [m]
      for (std::size_t i = 0; i < per_run; ++i) {
        const double dp = 0.5e6 + 5.5e6 * static_cast<double>(i) / static_cast<double>(per_run - 1);
        const double model = 1e-4 * x * std::sqrt(dp);  // Q = C4 x sqrt(dp)
        const double law = dp < 3e6 ? model : 1.25 * model;
        const double measured = law * (1.0 + noise(rng));
        s.dp.push_back(dp);
        s.q.push_back(measured);
        s.rsre.push_back(RootSquaredRelativeError_pct(measured, model));  // eq 3.15
      }
    }
    return s;
  }();
  return samples;
}

void BM_ZoneMap_1M_Samples(benchmark::State& state) {
  const Samples& s = MillionSamples();
  const ZoneOptions options;  // 20 x 20 cells, mean %RSRE <= 10 %
  for (auto _ : state) {
    ZoneMap map = BuildZoneMap(s.dp, s.q, s.rsre, options);
    benchmark::DoNotOptimize(map);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSamples));
}
BENCHMARK(BM_ZoneMap_1M_Samples)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

BENCHMARK_MAIN();

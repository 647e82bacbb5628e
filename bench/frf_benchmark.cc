// The sysid frf speed goal: a 60 s chirp at 1 kHz (6e4 samples) from the CSV to the document and
// the Bode PNG in under 0.3 s of whole-process wall time (docs/frf.md gives that measurement).
// Here the estimate alone (Welch H1 and coherence with FFTW, the log grid), and the whole
// analysis (estimate, crossings, the p2ud fit in the frequency domain, the rate check), on the
// second-order-plus-delay chirp record of the frf tests.
#include <benchmark/benchmark.h>

#include "chirp_record.h"
#include "frf/frf_analysis.h"

namespace valvemap {
namespace {

const testing::ChirpRecord& Record() {
  static const testing::ChirpRecord record = [] {
    const double tw = 1.0 / (2.0 * 3.141592653589793 * 5.0);
    return testing::SimulateChirp({{1.0}, {tw * tw, tw, 1.0}}, 0.01, 1e-3, 60.0, 0.1, 100.0, 0.01, 1);
  }();
  return record;
}

void BM_WelchEstimate60sChirp(benchmark::State& state) {
  const testing::ChirpRecord& r = Record();
  for (auto _ : state) {
    Expected<FrequencyResponseEstimate> estimate = EstimateFrequencyResponse({{"chirp", r.u, r.y}}, r.ts_s);
    benchmark::DoNotOptimize(estimate);
  }
}
BENCHMARK(BM_WelchEstimate60sChirp)->Unit(benchmark::kMillisecond);

void BM_FrfAnalysis60sChirp(benchmark::State& state) {
  const testing::ChirpRecord& r = Record();
  FrfOptions options;
  options.model = "p2ud";
  for (auto _ : state) {
    Expected<FrfAnalysis> analysis = AnalyseFrequencyResponse({{"chirp", r.u, r.y}}, r.ts_s, options);
    benchmark::DoNotOptimize(analysis);
  }
}
BENCHMARK(BM_FrfAnalysis60sChirp)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

BENCHMARK_MAIN();

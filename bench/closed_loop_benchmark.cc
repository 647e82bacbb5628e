// valvesim lffc speed (the closed-loop and regression acceptance: keep the whole matrix run fast): one
// constant-velocity case and the whole Sec. 5.5 matrix, the runtime's LFFC in the loop on the cylinder circuit at 1 ms
// with 10 hydraulic substeps, on the exact-map loop of lib/proof/test/loop_fixture.h.
#include <benchmark/benchmark.h>

#include "proof/lffc_run.h"
#include "proof/loop_parameters.h"
#include "proof/test/loop_fixture.h"

namespace {

using namespace valvemap;

struct Loop {
  sim::Rig rig = proof::testing::ExactMapRig();
  vm_feedforward_controller controller{};
  Loop() {
    const proof::testing::ScratchDir dir("valvemap_closed_loop_benchmark");
    const Expected<proof::LoopInputs> inputs = proof::ReadLoopParameters(
        proof::testing::WriteLoopDocuments(dir, proof::testing::ExactMap(rig), proof::testing::ThesisCornerDesign()));
    controller = proof::MakeFeedforwardController(inputs->parameters, rig);
  }
};

void BM_LffcOneConstantCase(benchmark::State& state) {
  const Loop loop;
  proof::LffcCase c;
  for (const proof::LffcCase& m : proof::ThesisLffcMatrix()) {
    if (m.name == "const+0.2_5.52MPa") c = m;
  }
  for (auto _ : state) {
    proof::LffcResult r = proof::RunLffcCase(loop.rig, loop.controller, c, proof::LffcOptions{}, 0);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel("const+0.2_5.52MPa: 4.1 s simulated");
}
BENCHMARK(BM_LffcOneConstantCase)->Unit(benchmark::kMillisecond);

void BM_LffcWholeMatrix(benchmark::State& state) {
  const Loop loop;
  const std::vector<proof::LffcCase> cases = proof::ThesisLffcMatrix();
  for (auto _ : state) {
    auto results = proof::RunLffcMatrix(loop.rig, loop.controller, cases, proof::LffcOptions{});
    benchmark::DoNotOptimize(results);
  }
  state.SetLabel("34 cases, 324 s simulated");
}
BENCHMARK(BM_LffcWholeMatrix)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// The sysid speed goal: fitting a 100 s, 1 kHz main-stage step record (1e5 samples) takes under
// 0.2 s. The record: the thesis's main stage (eq 2.35) driven by a 30 kPa step of measured
// activation pressure, 2 um LVDT noise (fixed seed); m and k fixed, beta fitted, as in the
// thesis. A second case fits through the primary stage (third-order plant, eq 2.36).
// The whole-process `sysid fit` figure uses a 61.5 s, 1 kHz actuator-like record with three
// numeric columns (t s, v V, x mm; ActuatorRecord below), written by
//   build/bench/sysid_benchmark --write-record-csv actuator-61k.csv
//   build/apps/sysid fit actuator-61k.csv --input v --output x --model p1d --split 0.5
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>
#include <string_view>

#include "log/csv_writer.h"
#include "stage/lti_simulation.h"
#include "stage/main_step_fit.h"
#include "stage/process_fit.h"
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
    if (!fit || !fit->fit.summary.IsSolutionUsable()) state.SkipWithError("fit failed");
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
    if (!fit || !fit->fit.summary.IsSolutionUsable()) state.SkipWithError("fit failed");
  }
}
BENCHMARK(BM_FitMainStepVoltageInput)->Unit(benchmark::kMillisecond);

// 61,500 samples at 1 kHz of an actuator-like plant that a first-order-plus-dead-time model
// only approximates: 0.8 mm/V through lags of 80 ms and 12 ms and a 15 ms dead time, driven by
// a held random command (levels uniform in -2..2 V, held 0.2..2 s), 5 um Gaussian noise on
// the output (seed 61500), written at 6 significant digits as a rig log.
ResponseRecord ActuatorRecord() {
  const double ts = 1e-3;
  const std::size_t n = 61500;
  std::mt19937 random(61500);
  std::uniform_real_distribution<double> level(-2.0, 2.0), hold(0.2, 2.0);
  std::normal_distribution<double> noise(0.0, 5e-6);
  ResponseRecord record;
  record.name = "actuator-61k";
  record.ts_s = ts;
  while (record.u.size() < n) {
    const double v = level(random);
    const auto samples = static_cast<std::size_t>(hold(random) / ts);
    for (std::size_t k = 0; k < samples && record.u.size() < n; ++k) record.u.push_back(v);
  }
  const TransferFunction g{{0.8e-3}, {0.08 * 0.012, 0.08 + 0.012, 1.0}};
  record.y = SimulateResponse(g, record.u, ts, 0.015, 0.0);
  for (double& x : record.y) x += noise(random);
  return record;
}

// The inner fit of `sysid fit --model p1d --split 0.5` on that record: its first half.
void BM_FitProcessP1dActuator(benchmark::State& state) {
  ResponseRecord record = ActuatorRecord();
  record.u.resize(record.u.size() / 2);
  record.y.resize(record.y.size() / 2);
  const ProcessModelSpec spec = *ProcessModelSpecFromString("p1d");
  for (auto _ : state) {
    Expected<ProcessFit> fit = FitProcessModel({record}, spec);
    benchmark::DoNotOptimize(fit);
    if (!fit || !fit->fit.summary.IsSolutionUsable()) state.SkipWithError("fit failed");
  }
}
BENCHMARK(BM_FitProcessP1dActuator)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

int main(int argc, char** argv) {
  if (argc == 3 && std::string_view(argv[1]) == "--write-record-csv") {
    const valvemap::ResponseRecord record = valvemap::ActuatorRecord();
    std::vector<double> t(record.u.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * record.ts_s;
    constexpr int kRigDigits = 6;
    const auto written = valvemap::WriteRecording(
        argv[2], {}, {{"t", "s", t, 9}, {"v", "V", record.u, kRigDigits}, {"x", "mm", record.y, kRigDigits}});
    if (!written) std::fprintf(stderr, "%s\n", written.error().message.c_str());
    return written ? 0 : 3;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

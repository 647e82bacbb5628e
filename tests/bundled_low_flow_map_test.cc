// The closed loop's meter-in map as data/pipeline.toml fits it (valvemap fit on the bundled
// low-flow recordings, flow from the cylinder LVDT), against the simulator's true valve flow
// q_valve_true where the default arm's sinusoids run (1.5-1.8 mm at 4.82 and 5.51 MPa, either
// side of their 5.17 MPa supply; docs/closed-loop.md). With no position feedback a map
// that under-predicts there integrates into drift, so its bias is pinned; and the recordings
// must be at the loop's oil temperature, since eq 3.8 has no temperature term.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "log/csv_reader.h"
#include "orifice/orifice_model_file.h"
#include "proof/thesis_results.h"
#include "regress/case_run.h"
#include "regress/manifest.h"
#include "tool_run.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(VALVEMAP_SOURCE_DIR) / "data";

// Every bundled low-flow recording, both directions, says it was recorded at the oil
// temperature valvesim lffc runs at (the cooler set point, 38 degC): exact, a set point.
TEST(BundledLowFlowMap, RecordedAtTheClosedLoopsOilTemperature) {
  int files = 0;
  for (const char* folder : {"sim-lowflow", "sim-lowflow-out"}) {
    for (const auto& entry : fs::directory_iterator(kData / folder)) {
      std::vector<std::string> warnings;
      auto recording = ReadRecording(entry.path().string(), ReadOptions{}, &warnings);
      ASSERT_TRUE(recording.has_value()) << recording.error().message;
      const MetadataEntry* temperature = recording->FindMetadata("temperature");
      ASSERT_NE(temperature, nullptr) << entry.path();
      EXPECT_EQ(std::stod(temperature->text), thesis::kClosedLoopOil_degC) << entry.path();
      ++files;
    }
  }
  EXPECT_EQ(files, 2 * 126);  // 21 openings x 6 supplies, each direction (scripts/make-data)
}

// The pipeline's meter-in fit step (the one writing model.json), run in-process on the bundled
// data, then the map's mean flow over each run's held samples (t >= 1.5 s, the spool settled)
// against the mean of q_valve_true there. Measured: -2.8 / -2.5 / -1.1 / -0.4 % at 1.5-1.8 mm,
// 4.82 MPa, -2.8 / -1.9 / -0.4 / +0.1 % at 5.51 MPa, mean |bias| 1.50 %. Tolerances: each point
// within -3.3 % .. +1.0 %, mean |bias| <= 1.7 %. The maps before fail: on the same
// data the map with relative residuals reads -3.9 % at 1.5 mm (fitted to 2 mm) or -4.5 % (to
// 2.6 mm, mean 2.26 %); the map before, from the 36 degC recordings, reads -6.3 % against the
// loop's 38 degC valve (mean 3.24 %).
TEST(BundledLowFlowMap, MeterInMapBiasAtTheArmsOperatingPoints) {
  auto pipeline = regress::ReadPipeline((kData / "pipeline.toml").string());
  ASSERT_TRUE(pipeline.has_value()) << pipeline.error().message;
  const fs::path work = fs::temp_directory_path() / ("valvemap_bundled_map_" + std::to_string(::getpid()));
  fs::create_directories(work);
  const std::string model = (work / "model.json").string();

  const regress::Step* fit = nullptr;
  for (const regress::Step& step : pipeline->steps) {
    const auto& a = step.args;
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
      if (a[0] == "valvemap" && a[1] == "fit" && a[i] == "-o" && a[i + 1] == "model.json") fit = &step;
    }
  }
  ASSERT_NE(fit, nullptr) << "data/pipeline.toml: no valvemap fit step writing model.json";
  auto args = regress::ExpandArguments(fit->args, kData.string(), work.string());
  ASSERT_TRUE(args.has_value()) << args.error();
  args->erase(args->begin());  // the tool's name
  for (std::size_t i = 0; i + 1 < args->size(); ++i) {
    if ((*args)[i] == "-o") (*args)[i + 1] = model;
  }
  const cli::Tool valvemap{"valvemap", "test", {SetupMapFitCommand}};
  std::string printed;
  ASSERT_EQ(testing::RunToolOn(valvemap, *args, &printed), 0);
  auto map = ReadOrificeModel(model);
  ASSERT_TRUE(map.has_value()) << map.error().message;

  double sum_abs_bias = 0.0;
  int points = 0;
  for (const char* supply : {"4.82", "5.51"}) {
    for (const char* opening : {"1.5", "1.6", "1.7", "1.8"}) {
      const std::string file = "low-flow_x" + std::string(opening) + "mm_ps" + supply + "MPa.csv";
      ReadOptions truth;
      truth.column_overrides[Role::kFlow] = "q_valve_true";
      std::vector<std::string> warnings;
      auto run = ReadRecording((kData / "sim-lowflow" / file).string(), truth, &warnings);
      ASSERT_TRUE(run.has_value()) << run.error().message;
      const auto t = run->Values(Role::kTime), x = run->Values(Role::kSpool), dp = run->Values(Role::kPressureDrop),
                 q = run->Values(Role::kFlow);
      double predicted = 0.0, measured = 0.0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < 1.5 || dp[i] <= 0.0) continue;
        predicted += map->model.Flow(x[i], dp[i]);
        measured += q[i];
      }
      ASSERT_GT(measured, 0.0) << file;
      const double bias = predicted / measured - 1.0;
      EXPECT_GE(bias, -0.033) << file;
      EXPECT_LE(bias, 0.010) << file;
      sum_abs_bias += std::abs(bias);
      ++points;
    }
  }
  EXPECT_LE(sum_abs_bias / points, 0.017);
  fs::remove_all(work);
}

}  // namespace
}  // namespace valvemap

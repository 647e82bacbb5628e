// valvemap zone through its Run... function: exit codes (0 zone, 1 empty zone, 2 bad flag,
// 3 bad input), pinned messages, the zone.json fields checks rely on, byte-identical outputs
// (the zone acceptance).
#include "valvemap/zone_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/json_document.h"
#include "cylinder_recording.h"
#include "log/csv_writer.h"
#include "orifice/orifice_model_file.h"
#include "orifice/thesis_coefficients.h"
#include "stream_capture.h"

namespace valvemap {
namespace {

// A run's mean %RSRE from 4000 ramp samples against the continuous fraction above the break:
// the ramp's discretisation moves the fraction by < 1 sample in 4000, 0.005 % of 20 %.
constexpr double kRunMeanTolerance = 0.01;  // [%]

using testing::CerrCapture;
using testing::ReadAll;

// Rig files written once per test: static runs (spool held, dp ramped 0.5..5 MPa, 1 kHz) whose
// flow follows Q = 1e-4 x sqrt(dp) below 3 MPa and 1.25 times that above, and model files.
class ZoneCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() / ("valvemap_zone_command_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
    for (int k = 0; k < 4; ++k) {
      const double x = 1.0e-3 + 0.4e-3 * k;
      std::vector<double> t, xs, dp, q;
      for (int i = 0; i < 4000; ++i) {
        const double p = 0.5e6 + 4.5e6 * i / 3999.0;
        t.push_back(i * 1e-3);
        xs.push_back(x);
        dp.push_back(p);
        q.push_back(1e-4 * x * std::sqrt(p) * (p < 3e6 ? 1.0 : 1.25));
      }
      const std::string path = Path("run" + std::to_string(k) + ".csv");
      ASSERT_TRUE(WriteRecording(path, {{"procedure", "static-flow"}},
                                 {{"t", "s", t}, {"x", "mm", xs}, {"dp", "MPa", dp}, {"q", "L/min", q}}));
      runs_.push_back(path);
    }
    WriteModel("model.json", 1e-4);
    WriteModel("half.json", 0.5e-4);  // 50 % low everywhere: no cell within 10 %
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::string Path(const std::string& name) const { return (directory_ / name).string(); }

  void WriteModel(const std::string& name, double c4) {
    ModifiedOrifice model;
    model.c = {0.0, 0.0, 0.0, c4, 0.0, 0.0};
    model.domain = {0.0, 4e-3, 0.0, 6e6, 0.0, 1e-3};
    const auto text = SerializeDocument(OrificeModelDocument(model));
    ASSERT_TRUE(text);
    ASSERT_TRUE(WriteFileAtomically(Path(name), *text));
  }

  ZoneCommandOptions Options(const std::string& model) const {
    ZoneCommandOptions options;
    options.model_path = Path(model);
    options.runs = runs_;
    options.grid = "10x10";
    return options;
  }

  std::filesystem::path directory_;
  std::vector<std::string> runs_;
};

// The zone from the flow from displacement: eq 3.8 cylinder runs (cylinder_recording.h; the
// meter column reads 0) under their own true law. The displacement flow's error is the LVDT's
// noise over 7-35 L/min flows, far below 1 %, so every run passes well inside 1 % mean %RSRE.
TEST_F(ZoneCommandTest, FlowFromDisplacementUnderTheTrueLaw) {
  ModifiedOrifice truth;
  truth.c = thesis::kOptimizedCoefficients;
  truth.domain = {0.0, 4e-3, 0.0, 7e6, 0.0, 1e-3};
  const auto text = SerializeDocument(OrificeModelDocument(truth));
  ASSERT_TRUE(text);
  ASSERT_TRUE(WriteFileAtomically(Path("truth.json"), *text));
  ZoneCommandOptions options = Options("truth.json");
  options.runs.clear();
  int file = 0;
  for (const std::string& run : testing::Eq38CylinderRuns(truth.c)) {
    options.runs.push_back(Path(std::to_string(++file) + "_cylinder.csv"));
    std::ofstream(options.runs.back()) << run;
  }
  options.flow_source.displacement_column = "cyl";
  options.output.output_path = Path("displacement_zone.json");
  std::ostringstream out;
  testing::CerrCapture cerr;
  ASSERT_EQ(RunZone(options, out), 0) << cerr.text() << out.str();
  EXPECT_NE(out.str().find("Flow from displacement (piston area x centred least-squares velocity):"),
            std::string::npos);
  const nlohmann::json document = nlohmann::json::parse(ReadAll(Path("displacement_zone.json")));
  EXPECT_EQ(document["flow_source"]["kind"], "displacement");
  EXPECT_EQ(document["provenance"]["options"]["flow_source"]["flow_from_displacement"], "cyl");
  ASSERT_EQ(document["runs"].size(), 7u);
  for (const auto& run : document["runs"]) {
    EXPECT_TRUE(run["pass"].get<bool>());
    EXPECT_LT(run["mean_rsre_percent"].get<double>(), 1.0) << run["source"];
  }
}

TEST_F(ZoneCommandTest, WritesTheZoneDocumentAndFigure) {
  ::setenv("SOURCE_DATE_EPOCH", "0", 1);
  ZoneCommandOptions options = Options("model.json");
  options.output.output_path = Path("zone.json");
  options.png_path = Path("zone.png");
  std::ostringstream out;
  ASSERT_EQ(RunZone(options, out), 0);
  EXPECT_NE(out.str().find("zone of confidence: mean %RSRE <= 10 % on dp,q, 10 x 10 cells"), std::string::npos)
      << out.str();
  const nlohmann::json document = nlohmann::json::parse(ReadAll(Path("zone.json")));
  EXPECT_EQ(document["schema"], "valvemap/zone/1");
  EXPECT_EQ(document["axes"], (nlohmann::json{"dp_Pa", "q_m3_per_s"}));
  EXPECT_FALSE(document["empty"].get<bool>());
  ASSERT_FALSE(document["polygons"].empty());
  EXPECT_EQ(document["polygon"], document["polygons"][0]);
  // The zone is the part below 3 MPa: the rectangle and every vertex lie below it, within the
  // cell holding the break (10 log cells over 0.5..5 MPa: a factor 10^0.1 = 1.26 each).
  const double break_cell = 3e6 * std::pow(10.0, 0.1);
  EXPECT_LE(document["rectangle"]["max"][0].get<double>(), break_cell);
  for (const auto& vertex : document["polygon"]) EXPECT_LE(vertex[0].get<double>(), break_cell);
  ASSERT_EQ(document["runs"].size(), 4u);
  // (5 - 3) / 4.5 = 44 % of each run lies above the break at 20 %: a mean of 8.9 %, a pass.
  for (const auto& run : document["runs"]) {
    EXPECT_TRUE(run["pass"].get<bool>()) << run["file"];
    EXPECT_NEAR(run["mean_rsre_percent"].get<double>(), 20.0 * 2.0 / 4.5, kRunMeanTolerance);
  }
  EXPECT_EQ(document["dynamic"].size(), 0u);
  EXPECT_FALSE(document.contains("delay_s"));
  EXPECT_EQ(document["provenance"]["tool"], "valvemap zone");

  // Same input, same bytes: the document (SOURCE_DATE_EPOCH fixes its date) and the PNG.
  const std::string first_json = ReadAll(Path("zone.json"));
  const std::string first_png = ReadAll(Path("zone.png"));
  ASSERT_GT(first_png.size(), 1000u);
  std::ostringstream again;
  ASSERT_EQ(RunZone(options, again), 0);
  EXPECT_EQ(ReadAll(Path("zone.json")), first_json);
  EXPECT_EQ(ReadAll(Path("zone.png")), first_png);
  ::unsetenv("SOURCE_DATE_EPOCH");
}

TEST_F(ZoneCommandTest, EmptyZoneIsExitOneWithAClearMessage) {
  ZoneCommandOptions options = Options("half.json");
  options.output.output_path = Path("empty.json");
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunZone(options, out), 1);
  EXPECT_NE(cerr.text().find("valvemap zone: empty zone: no cell with at least 20 samples has "
                             "mean %RSRE <= 10 % (best cell 50 %)"),
            std::string::npos)
      << cerr.text();
  const nlohmann::json document = nlohmann::json::parse(ReadAll(Path("empty.json")));
  EXPECT_TRUE(document["empty"].get<bool>());
  EXPECT_TRUE(document["polygons"].empty());
  EXPECT_TRUE(document["polygon"].is_null());
  EXPECT_TRUE(document["rectangle"].is_null());
}

TEST_F(ZoneCommandTest, BadFlagsAreUsageErrors) {
  std::ostringstream out;
  {
    ZoneCommandOptions options = Options("model.json");
    options.axes = "q,dp";
    CerrCapture cerr;
    EXPECT_EQ(RunZone(options, out), 2);
    EXPECT_EQ(cerr.text(), "valvemap zone: expected --axes dp,q or x,dp, got \"q,dp\"\n");
  }
  {
    ZoneCommandOptions options = Options("model.json");
    options.grid = "12";
    CerrCapture cerr;
    EXPECT_EQ(RunZone(options, out), 2);
    EXPECT_EQ(cerr.text(), "valvemap zone: expected --grid NxM (e.g. 20x20), got \"12\"\n");
  }
  {
    ZoneCommandOptions options = Options("model.json");
    options.statistic = "median";
    CerrCapture cerr;
    EXPECT_EQ(RunZone(options, out), 2);
    EXPECT_EQ(cerr.text(), "valvemap zone: expected --statistic mean or p95, got \"median\"\n");
  }
}

TEST_F(ZoneCommandTest, BadInputIsExitThree) {
  std::ostringstream out;
  ZoneCommandOptions options = Options("model.json");
  ASSERT_TRUE(WriteRecording(Path("noflow.csv"), {},
                             {{"t", "s", {0.0, 1.0}}, {"x", "mm", {1e-3, 1e-3}}, {"dp", "MPa", {1e6, 1e6}}}));
  options.runs = {Path("noflow.csv")};
  CerrCapture cerr;
  EXPECT_EQ(RunZone(options, out), 3);
  EXPECT_EQ(cerr.text(),
            "valvemap zone: " + Path("noflow.csv") + ": expected columns for roles x, dp (or p1 and p2) and q\n");
}

}  // namespace
}  // namespace valvemap

// Both metering edges of port A fitted by displacement alone through valvemap fit --edge
// --flow-from-displacement (RunMapFit), on cylinder runs whose true law is eq 3.8
// (tests/support/cylinder_recording.h: a 10 um-noise, 5 um-step LVDT at 100 Hz, the area in
// in^2 in the metadata, no flow column): the meter-in edge P->A from the blank side filling, the
// meter-out edge A->T from it emptying. Both take the blank side's area, though the metadata
// also gives the rod side's: port A is the blank side whichever way the cylinder moves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cylinder_recording.h"
#include "orifice/modified_orifice.h"
#include "orifice/orifice_model_file.h"
#include "orifice/thesis_coefficients.h"
#include "stream_capture.h"
#include "valvemap/fit_command.h"
#include "valvemap/predict_command.h"

namespace valvemap {
namespace {

using testing::CerrCapture;
using testing::Eq38Edge;

// The meter-out edge's own law: the thesis's S_optimized set with a smaller edge (C1, C2, C4, C5
// x 0.8) and slower exponentials, so a map that reused the meter-in law would miss it by 20 %.
constexpr std::array<double, 6> kMeterOutLaw = {0.8 * 2.0661e-11, 0.8 * 6.7309e-11, -9000.0,
                                                0.8 * 6.313e-4,   0.8 * 3.0e-3,     -10000.0};

// The recorded operating points of Eq38CylinderRuns: |x| 0.04..0.28 mm by 0.04 mm at each dP.
constexpr std::array<double, 4> kHolds_Pa = {1.5e6, 3e6, 4.5e6, 6e6};

// RMS relative error of `map` against `truth` at the recorded operating points.
double RmsRelativeError(const ModifiedOrifice& map, const std::array<double, 6>& truth) {
  double sum = 0.0;
  int count = 0;
  for (int i = 1; i <= 7; ++i) {
    for (const double dp : kHolds_Pa) {
      const double x = 4e-5 * i;
      const double r = map.Flow(x, dp) / ModifiedOrificeFlow(truth, x, dp) - 1.0;
      sum += r * r;
      ++count;
    }
  }
  return std::sqrt(sum / count);
}

class EdgeDisplacementFitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        std::filesystem::temp_directory_path() / ("valvemap_edge_displacement_fit_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
    ::setenv("SOURCE_DATE_EPOCH", "1765540800", 1);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // Writes the runs of `edge` under `truth`, fits them with --edge `name` by displacement alone
  // and reads back the model it wrote.
  OrificeModelFile Fit(const std::array<double, 6>& truth, Eq38Edge edge, const std::string& name) {
    MapFitCommandOptions options;
    int file = 0;
    for (const std::string& text : testing::Eq38CylinderRuns(truth, edge)) {
      options.runs.push_back((directory_ / (name + std::to_string(++file) + ".csv")).string());
      std::ofstream(options.runs.back()) << text;
    }
    options.edge = name;
    options.flow_source.displacement_column = "cyl";
    options.output.output_path = (directory_ / (name + ".json")).string();
    std::ostringstream out;
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 0) << cerr.text() << out.str();
    runs_ = options.runs;
    model_path_ = options.output.output_path;
    Expected<OrificeModelFile> model = ReadOrificeModel(options.output.output_path);
    EXPECT_TRUE(model.has_value());
    return model ? *model : OrificeModelFile{};
  }

  std::filesystem::path directory_;
  std::vector<std::string> runs_;  // of the last Fit
  std::string model_path_;         // the model it wrote
};

constexpr double kLawTolerance = 0.03;  // the acceptance figure: 3 % RMS relative

TEST_F(EdgeDisplacementFitTest, MeterInEdgeFromTheBlankSideFilling) {
  const OrificeModelFile fitted = Fit(thesis::kOptimizedCoefficients, Eq38Edge::kPA, "PA");
  const nlohmann::ordered_json& document = fitted.document;
  ASSERT_TRUE(document.contains("flow_source"));
  EXPECT_EQ(document["edge"]["name"], "PA");
  EXPECT_EQ(document["branch"], "positive");
  EXPECT_EQ(document["flow_source"]["kind"], "displacement");
  EXPECT_EQ(document["flow_source"]["side"], "blank");
  EXPECT_DOUBLE_EQ(document["flow_source"]["area_m2"].get<double>(), testing::kPistonArea_m2);
  const double error = RmsRelativeError(fitted.model, thesis::kOptimizedCoefficients);
  std::printf("P->A by displacement: RMS relative error %.3g %% against the true law\n", 100.0 * error);
  EXPECT_LE(error, kLawTolerance);
}

TEST_F(EdgeDisplacementFitTest, MeterOutEdgeFromTheBlankSideEmptying) {
  const OrificeModelFile fitted = Fit(kMeterOutLaw, Eq38Edge::kAT, "AT");
  const nlohmann::ordered_json& document = fitted.document;
  ASSERT_TRUE(document.contains("flow_source"));
  EXPECT_EQ(document["edge"]["name"], "AT");
  EXPECT_EQ(document["branch"], "negative");
  // The rod area is there (1 in^2) but A->T empties the blank side: its area throughout.
  EXPECT_DOUBLE_EQ(document["flow_source"]["rod_area_m2"].get<double>(), testing::kEq38RodArea_m2);
  EXPECT_EQ(document["flow_source"]["side"], "blank");
  const double error = RmsRelativeError(fitted.model, kMeterOutLaw);
  std::printf("A->T by displacement: RMS relative error %.3g %% against the true law\n", 100.0 * error);
  EXPECT_LE(error, kLawTolerance);
}

// valvemap predict reads a one-edge map's recordings on its edge, as the fit did: the A->T map
// on a retraction run (no dp column; dP = p1 - pt) against its flow from displacement (blank
// side), whose noise is the LVDT's through the window, well under 0.1 % of these flows (the
// first run's, |x| = 0.04 mm: 6.5-14.3 L/min).
TEST_F(EdgeDisplacementFitTest, PredictReadsTheMeterOutMapOnItsEdge) {
  Fit(kMeterOutLaw, Eq38Edge::kAT, "AT");
  PredictCommandOptions predict;
  predict.model_path = model_path_;
  predict.run_path = runs_.front();
  predict.output_path = (directory_ / "predicted.csv").string();
  predict.flow_source.displacement_column = "cyl";
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunPredict(predict, out), 0) << cerr.text();
  double mean_pct = 0.0, max_pct = 0.0;
  ASSERT_EQ(std::sscanf(out.str().substr(out.str().find("mean %RSRE")).c_str(), "mean %%RSRE %lf %%, max %lf %%",
                        &mean_pct, &max_pct),
            2)
      << out.str();
  std::printf("predict A->T: mean %%RSRE %.3g %%, max %.3g %%\n", mean_pct, max_pct);
  EXPECT_LT(mean_pct, 0.1);
  EXPECT_NE(out.str().find("cyl [mm], blank side 1141.93 mm^2 (metadata); window "), std::string::npos) << out.str();
}

}  // namespace
}  // namespace valvemap

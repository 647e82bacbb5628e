// The meter-out (A->T) map from the virtual rig's retraction runs (valvesim low-flow, the arm
// lowered under its own weight with the spool negative), fitted with valvemap fit --edge AT on
// the flow meter at the cap port, against the simulator's true A->T law (lib/sim
// spool_flow_law.h Edge at s = -x, dP = p1 - pt; q_valve_true) at the recorded points, beside
// the same fit on the true flow itself (--column q=q_valve_true). And the --edge errors of the
// command line, with their exact texts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "base/json_document.h"
#include "log/csv_reader.h"
#include "orifice/orifice_model_file.h"
#include "sim/procedures.h"
#include "stream_capture.h"
#include "valvemap/fit_command.h"

namespace valvemap {
namespace {

using testing::CerrCapture;

class MeterOutFitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                           ("valvemap_meter_out_fit_test_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*directory_);
    ::setenv("SOURCE_DATE_EPOCH", "1765540800", 1);
    sim::SimulationSetup setup;
    setup.seed = 102;
    // The retraction half of scripts/make-data's low-flow set (its seed, grid and rate; a
    // coarser grid leaves C2 undetermined: the fit then writes no model).
    sim::LowFlowOptions options;
    options.sample_rate_Hz = 10.0;
    options.extension = false;
    auto runs = sim::SimulateLowFlow(setup, options);
    ASSERT_TRUE(runs.has_value()) << runs.error().message;
    auto files = sim::WriteRuns(*runs, directory_->string());
    ASSERT_TRUE(files.has_value()) << files.error().message;
    runs_ = new std::vector<std::string>(*files);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*directory_);
    delete directory_;
    delete runs_;
  }
  static std::string Path(const std::string& name) { return (*directory_ / name).string(); }

  // Fits the retraction runs' A->T edge into `name`; `flow_column` overrides role q.
  static nlohmann::ordered_json Fit(const std::string& name, const std::string& flow_column) {
    MapFitCommandOptions fit;
    fit.runs = *runs_;
    fit.edge = "AT";
    fit.samples = true;
    // Absolute weighting (eq 3.9): relative weighting, with or without a robust loss, ends
    // unconverged (Ceres NO_CONVERGENCE) on these recordings.
    fit.weighting = "absolute";
    if (!flow_column.empty()) fit.ingest.columns = {"q=" + flow_column};
    fit.output.output_path = Path(name);
    std::ostringstream out;
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(fit, out), 0) << cerr.text() << out.str();
    auto document = ReadDocument(Path(name), "orifice-model", 1);
    EXPECT_TRUE(document.has_value());
    return document ? *document : nlohmann::ordered_json();
  }

  // Mean %RSRE (eq 3.15) of `name`'s map against q_valve_true at the recorded samples with the
  // A->T edge open (x < -0.01 mm, dP = p1 - pt > 0); only those where the meter reads a flow
  // when `metered_only`.
  static double MeanRsreAgainstTruth(const std::string& name, bool metered_only) {
    const Expected<OrificeModelFile> model = ReadOrificeModel(Path(name));
    EXPECT_TRUE(model.has_value());
    double sum = 0.0;
    std::size_t count = 0;
    for (const std::string& run : *runs_) {
      std::vector<std::string> warnings;
      ReadOptions read;
      const Expected<Recording> r = ReadRecording(run, read, &warnings);
      EXPECT_TRUE(r.has_value());
      const Column* truth = nullptr;
      for (const Column& c : r->columns) {
        if (c.name == "q_valve_true") truth = &c;
      }
      const auto x = r->Values(Role::kSpool), p1 = r->Values(Role::kPressureA), pt = r->Values(Role::kTank);
      const auto q = r->Values(Role::kFlow);
      for (std::size_t i = 0; i < r->rows; ++i) {
        const double dp = p1[i] - pt[i];
        if (!(x[i] < -1e-5) || !(dp > 0.0) || !(truth->values[i] > 0.0) || (metered_only && q[i] == 0.0)) continue;
        sum += 100.0 * std::abs(model->model.Flow(-x[i], dp) - truth->values[i]) / truth->values[i];
        ++count;
      }
    }
    return sum / static_cast<double>(count);
  }

  static std::filesystem::path* directory_;
  static std::vector<std::string>* runs_;
};

std::filesystem::path* MeterOutFitTest::directory_ = nullptr;
std::vector<std::string>* MeterOutFitTest::runs_ = nullptr;

TEST_F(MeterOutFitTest, MapFromTheMeterMatchesTheTrueAtoTLaw) {
  const nlohmann::ordered_json meter = Fit("at_meter.json", "");
  const nlohmann::ordered_json truth = Fit("at_truth.json", "q_valve_true");
  EXPECT_EQ(meter["edge"]["name"], "AT");
  EXPECT_EQ(meter["edge"]["dp"], "p1 - pt");
  EXPECT_EQ(meter["branch"], "negative");
  const double meter_metered = MeanRsreAgainstTruth("at_meter.json", true);
  const double truth_metered = MeanRsreAgainstTruth("at_truth.json", true);
  const double meter_all = MeanRsreAgainstTruth("at_meter.json", false);
  const double truth_all = MeanRsreAgainstTruth("at_truth.json", false);
  std::cout << "mean %RSRE against q_valve_true, where the meter reads a flow: meter fit " << meter_metered
            << " %, truth fit " << truth_metered << " %; at every open sample: " << meter_all << " %, " << truth_all
            << " %\n";
  // Measured (seed 102): 22.1 % and 54.8 % where the meter reads a flow (x >= 1.2 mm; the truth
  // fit also spans 0.2-1.2 mm, where the absolute weighting lets it trade those points away);
  // at every open sample 5958 % and 154 %: below 1.2 mm the meter reads 0 and its map
  // extrapolates, which only a flow from the cylinder's displacement can fix.
  constexpr double kRouteFactor = 1.5;        // the Done-when: within 1.5x of the fit on the truth
  constexpr double kMeteredBound_pct = 25.0;  // 22.1 % measured, deterministic (seeded)
  EXPECT_LE(meter_metered, kRouteFactor * truth_metered);
  EXPECT_LE(meter_metered, kMeteredBound_pct);
  EXPECT_GT(meter_all, kRouteFactor * truth_all);  // the meter cannot map the first openings
  EXPECT_TRUE(meter["deadzone"]["opening_m"].is_number());
  EXPECT_TRUE(truth["deadzone"]["opening_m"].is_number());
}

TEST_F(MeterOutFitTest, EdgeErrorsHaveExactTexts) {
  std::ofstream(Path("ports.csv")) << "t [s],x [mm],p1 [MPa],q [L/min]\n0,-2,3,-8\n";
  MapFitCommandOptions options;
  options.runs = {Path("ports.csv")};
  options.samples = true;
  options.edge = "AT";
  std::ostringstream out;
  {
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 3);
    EXPECT_EQ(cerr.text(), "valvemap fit: " + Path("ports.csv") +
                               ": --edge AT: expected columns for roles p1 and pt (dP = p1 - pt across A->T), "
                               "missing pt; headers found: t [s], x [mm], p1 [MPa], q [L/min]\n");
  }
  {
    options.edge = "AB";
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 2);
    EXPECT_EQ(cerr.text(), "valvemap fit: --edge: expected edge PA, AT, PB or BT, found \"AB\"\n");
  }
  {
    options.edge = "AT";
    options.branch = "positive";
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 2);
    EXPECT_EQ(cerr.text(),
              "valvemap fit: --branch positive contradicts --edge AT, which opens at x < 0 "
              "(branch negative); give one of them\n");
  }
}

}  // namespace
}  // namespace valvemap

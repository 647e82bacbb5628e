// valvemap fit / predict / invert through their Run... functions (the map-fit acceptance): the fit on the rig
// simulator's physical flow law beats the classical orifice by >= 3x and says so; byte-identical
// outputs; exit codes and pinned messages for bad input; invert and predict agree with the model.
#include "valvemap/fit_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "base/json_document.h"
#include "cylinder_recording.h"
#include "orifice/map_uncertainty.h"
#include "orifice/orifice_model_file.h"
#include "orifice/test/spool_law_recording.h"
#include "orifice/thesis_coefficients.h"
#include "sim/procedures.h"
#include "stream_capture.h"
#include "tolerance.h"
#include "valvemap/invert_command.h"
#include "valvemap/predict_command.h"

namespace valvemap {
namespace {

using testing::CerrCapture;
using testing::ReadAll;

// Static-flow recordings from the rig simulator (lib/sim: notch + full-edge orifices with a
// Reynolds-dependent discharge coefficient, not eq 3.8), written once for the suite.
class FitCommandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                           ("valvemap_fit_command_test_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*directory_);
    ::setenv("SOURCE_DATE_EPOCH", "1765540800", 1);  // reproducible provenance dates
    sim::SimulationSetup setup;
    setup.seed = 4;
    sim::StaticFlowOptions options;
    options.spool_m = {1.4e-3, 1.8e-3, 2.2e-3, 2.6e-3, 3.0e-3};
    auto runs = sim::SimulateStaticFlow(setup, options);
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

  // Fits the suite's recordings into `name` (a model document); the test fails otherwise.
  static void FitModel(const std::string& name) {
    MapFitCommandOptions fit;
    fit.runs = *runs_;
    fit.output.output_path = Path(name);
    std::ostringstream ignored;
    CerrCapture cerr;
    ASSERT_EQ(RunMapFit(fit, ignored), 0) << cerr.text();
  }

  static std::filesystem::path* directory_;
  static std::vector<std::string>* runs_;
};

std::filesystem::path* FitCommandTest::directory_ = nullptr;
std::vector<std::string>* FitCommandTest::runs_ = nullptr;

TEST_F(FitCommandTest, BeatsTheClassicalOrificeOnTheSimulatorAndSaysSo) {
  MapFitCommandOptions options;
  options.runs = *runs_;
  options.output.output_path = Path("model.json");
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunMapFit(options, out), 0) << cerr.text() << out.str();
  const auto document = ReadDocument(Path("model.json"), "orifice-model", 1);
  ASSERT_TRUE(document.has_value()) << document.error().message;
  const double modified = (*document)["fit"]["mean_rsre_pct"].get<double>();
  const double classical = (*document)["baselines"]["turbulent_orifice"]["mean_rsre_pct"].get<double>();
  // The map-fit acceptance: at least 3x lower mean %RSRE than the classical orifice, and the report says so.
  constexpr double kRequiredImprovement = 3.0;
  EXPECT_GE(classical, kRequiredImprovement * modified) << out.str();
  EXPECT_TRUE((*document)["comparison"]["modified_beats_turbulent_3x"].get<bool>());
  EXPECT_NE(out.str().find("(meets the 3x acceptance)"), std::string::npos) << out.str();
  EXPECT_EQ((*document)["fit"]["weighting"], "relative");
  EXPECT_TRUE((*document)["baselines"]["curve_fit"].contains("mean_rsre_pct"));
}

TEST_F(FitCommandTest, SameInputSameOutputByteForByte) {
  MapFitCommandOptions options;
  options.runs = *runs_;
  CerrCapture cerr;
  std::ostringstream first, second;
  options.output.output_path = Path("a.json");
  ASSERT_EQ(RunMapFit(options, first), 0);
  options.output.output_path = Path("b.json");
  ASSERT_EQ(RunMapFit(options, second), 0);
  EXPECT_EQ(first.str(), second.str());
  // Provenance options are the same; only the output path differs, which is not recorded.
  EXPECT_EQ(ReadAll(Path("a.json")), ReadAll(Path("b.json")));
}

TEST_F(FitCommandTest, OneSpoolPositionIsUnidentifiableExitOneNoModel) {
  MapFitCommandOptions options;
  options.runs = {runs_->front()};
  options.samples = true;  // thousands of points, all at one spool position
  options.output.output_path = Path("one.json");
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunMapFit(options, out), 1);
  EXPECT_FALSE(std::filesystem::exists(Path("one.json")));
  EXPECT_NE(cerr.text().find("valvemap fit: unidentifiable: the data do not determine every "
                             "coefficient"),
            std::string::npos)
      << cerr.text();
  // (The samples of the spool's travel to its set point form a second, short group.)
  EXPECT_NE(cerr.text().find("spool position(s): the exponents C3, C6 need at least 3"), std::string::npos)
      << cerr.text();
  EXPECT_NE(out.str().find("Identifiability: singular values of the scaled Jacobian"), std::string::npos);
  // No identifiable map at all: the other start and the huber loss were tried, no reduction
  // (fewer than 3 spool positions); the exact last line.
  const std::string text = cerr.text();
  const std::size_t last = text.rfind('\n', text.size() - 2) + 1;
  EXPECT_EQ(text.substr(last),
            "valvemap fit: unidentifiable: the data do not determine every coefficient: singular "
            "value ratio 0 < 1e-07 along +1.00 C2; +1.00 C6; +0.85 C3 -0.52 C4; +0.52 C3 +0.85 C4; "
            "+1.00 C1 (2 spool position(s): the exponents C3, C6 need at least 3) - unresolved: the "
            "other starts and the huber loss are degenerate too; " +
                Path("one.json") + " not written\n");
}

TEST_F(FitCommandTest, NegativeSpoolWithoutBranchIsBadInput) {
  std::ofstream(Path("negative.csv")) << "t [s],x [mm],dp [MPa],q [L/min]\n0,0.5,3,10\n0.1,-0.5,3,-10\n";
  MapFitCommandOptions options;
  options.runs = {Path("negative.csv")};
  options.samples = true;  // every sample is fitted, so the x < 0 one is checked
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunMapFit(options, out), 3);
  EXPECT_EQ(cerr.text(), "valvemap fit: " + Path("negative.csv") +
                             ":3:5: expected x > 0 (meter-in) without --branch, got x = -0.5 mm (1 "
                             "fitted sample on the x < 0 side); choose --branch positive, negative "
                             "(fit the x < 0 side on |x|) or mirrored (both sides on |x|)\n");
}

// The flow from displacement through the command: eq 3.8 cylinder runs (the meter column reads
// 0), the column named by its header after renaming it off every alias.
TEST_F(FitCommandTest, FlowFromDisplacementWritesItsSourceIntoTheModel) {
  MapFitCommandOptions options;
  int file = 0;
  for (std::string text : testing::Eq38CylinderRuns(thesis::kOptimizedCoefficients)) {
    text.replace(text.find("cyl [mm]"), 8, "lvdt 2 [mm]");
    options.runs.push_back(Path("cylinder" + std::to_string(++file) + ".csv"));
    std::ofstream(options.runs.back()) << text;
  }
  options.flow_source.displacement_column = "lvdt 2";
  options.output.output_path = Path("displacement_model.json");
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunMapFit(options, out), 0) << cerr.text() << out.str();
  EXPECT_NE(out.str().find("Flow from displacement (piston area x centred least-squares "
                           "velocity):"),
            std::string::npos);
  EXPECT_NE(out.str().find("lvdt 2 [mm], blank side 1141.93 mm^2 (metadata); window "), std::string::npos) << out.str();
  const nlohmann::json document = nlohmann::json::parse(ReadAll(options.output.output_path));
  const nlohmann::json& source = document["flow_source"];
  EXPECT_EQ(source["kind"], "displacement");
  EXPECT_EQ(source["column"], "lvdt 2 [mm]");
  EXPECT_EQ(source["side"], "blank");
  EXPECT_EQ(source["lag_s"], 0.0);
  EXPECT_DOUBLE_EQ(source["area_m2"].get<double>(), testing::kPistonArea_m2);
  EXPECT_GT(source["window_s"].get<double>(), 0.0);
  EXPECT_EQ(source["files"].size(), 7u);
  EXPECT_EQ(document["provenance"]["options"]["flow_source"]["flow_from_displacement"], "lvdt 2");
}

TEST_F(FitCommandTest, FlowFromDisplacementWithoutAreaIsBadInput) {
  std::string text = "t [s],x [mm],dp [MPa],cyl [mm]\n";
  for (int k = 0; k < 20; ++k) text += std::to_string(0.1 * k) + ",1,3," + std::to_string(0.5 * k) + "\n";
  std::ofstream(Path("no_area.csv")) << text;
  MapFitCommandOptions options;
  options.runs = {Path("no_area.csv")};
  options.flow_source.displacement_column = "cyl";
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunMapFit(options, out), 3);
  EXPECT_EQ(cerr.text(), "valvemap fit: " + Path("no_area.csv") +
                             ": no piston area for the flow from displacement: give "
                             "--piston-area-m2 A or the metadata line '# piston_area_m2: A' (or "
                             "'# piston area: A UNIT', any area unit)\n");
}

TEST_F(FitCommandTest, DefaultModelRecordsTheMeterAsItsFlowSource) {
  FitModel("meter_model.json");
  const nlohmann::json document = nlohmann::json::parse(ReadAll(Path("meter_model.json")));
  EXPECT_EQ(document["flow_source"], nlohmann::json({{"kind", "meter"}}));
}

TEST_F(FitCommandTest, BadLossIsAUsageError) {
  MapFitCommandOptions options;
  options.runs = *runs_;
  options.loss = "l1";
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunMapFit(options, out), 2);
  EXPECT_EQ(cerr.text(), "valvemap fit: expected --loss none, huber or cauchy, got \"l1\"\n");
}

TEST_F(FitCommandTest, BadFixValuesAreUsageErrors) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"C7=1"}, "valvemap fit: --fix \"C7=1\": expected Ck=VALUE with k in 1..6, e.g. C2=0\n"},
      {{"C2"}, "valvemap fit: --fix \"C2\": expected Ck=VALUE with k in 1..6, e.g. C2=0\n"},
      {{"C2=abc"}, "valvemap fit: --fix \"C2=abc\": expected a finite number (SI) after \"C2=\"\n"},
      {{"C2=1e-9x"}, "valvemap fit: --fix \"C2=1e-9x\": expected a finite number (SI) after \"C2=\"\n"},
      {{"C3=inf"}, "valvemap fit: --fix \"C3=inf\": expected a finite number (SI) after \"C3=\"\n"},
      {{"C2=0", "C2=1"}, "valvemap fit: --fix: C2 is held twice\n"},
      {{"C1=0", "C2=0", "C3=0", "C4=0", "C5=0", "C6=0"},
       "valvemap fit: at least one coefficient must stay free, all six are held\n"},
  };
  for (const auto& [fix, message] : cases) {
    MapFitCommandOptions options;
    options.runs = *runs_;
    options.fix = fix;
    std::ostringstream out;
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 2) << fix.front();
    EXPECT_EQ(cerr.text(), message);
  }
}

TEST_F(FitCommandTest, BadBootstrapFlagsAreUsageErrors) {
  const std::vector<std::pair<std::optional<long long>, std::string>> cases = {
      {0, "valvemap fit: --bootstrap 0: expected a number of replicates >= 1\n"},
      {-5, "valvemap fit: --bootstrap -5: expected a number of replicates >= 1\n"},
      {std::nullopt, "valvemap fit: --seed: goes with --bootstrap\n"},
  };
  for (const auto& [replicates, message] : cases) {
    MapFitCommandOptions options;
    options.runs = *runs_;
    options.bootstrap = replicates;
    if (!replicates) options.seed = 3;
    std::ostringstream out;
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 2) << message;
    EXPECT_EQ(cerr.text(), message);
  }
}

// The bootstrap in the document and the table: its seed recorded (the default when none is
// given), same seed the same document byte for byte, another seed other intervals.
TEST_F(FitCommandTest, BootstrapIsRecordedAndFollowsItsSeed) {
  auto fit = [&](std::optional<std::uint64_t> seed, const std::string& name, std::string* table) {
    MapFitCommandOptions options;
    options.runs = *runs_;
    options.bootstrap = 20;
    options.seed = seed;
    options.output.output_path = Path(name);
    std::ostringstream out;
    CerrCapture cerr;
    EXPECT_EQ(RunMapFit(options, out), 0) << cerr.text();
    if (table != nullptr) *table = out.str();
    return ReadAll(Path(name));
  };
  std::string table;
  const std::string first = fit(std::nullopt, "boot_a.json", &table);
  EXPECT_EQ(fit(kDefaultBootstrapSeed, "boot_b.json", nullptr), first);
  const nlohmann::json document = nlohmann::json::parse(first);
  const nlohmann::json other = nlohmann::json::parse(fit(2, "boot_c.json", nullptr));
  EXPECT_EQ(document["bootstrap"]["replicates"], 20);
  EXPECT_EQ(document["bootstrap"]["seed"], kDefaultBootstrapSeed);
  EXPECT_EQ(document["provenance"]["options"]["bootstrap"], 20);
  EXPECT_EQ(document["provenance"]["options"]["seed"], kDefaultBootstrapSeed);
  EXPECT_EQ(other["bootstrap"]["seed"], 2);
  EXPECT_NE(other["bootstrap"]["ci95_low"]["C6"], document["bootstrap"]["ci95_low"]["C6"]);
  const int failed = document["bootstrap"]["failed_refits"].get<int>();
  EXPECT_LT(failed, 20);
  for (const char* c : {"C1", "C2", "C3", "C4", "C5", "C6"}) {
    // The percentile interval holds the fitted value's neighbourhood: its ends straddle it.
    const double value = document["coefficients"][c].get<double>();
    EXPECT_LE(document["bootstrap"]["ci95_low"][c].get<double>(), value + 3.0 * document["stderr"][c].get<double>())
        << c;
    EXPECT_GE(document["bootstrap"]["ci95_high"][c].get<double>(), value - 3.0 * document["stderr"][c].get<double>())
        << c;
    EXPECT_GT(document["bootstrap"]["stderr"][c].get<double>(), 0.0) << c;
  }
  EXPECT_NE(table.find("Parametric bootstrap: 20 replicates (seed 1), " + std::to_string(failed) + " failed refits\n"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("linear 95 % interval  linear SE     bootstrap 95 % interval    boot SE  unit\n"),
            std::string::npos)
      << table;
}

TEST_F(FitCommandTest, AHeldCoefficientIsRecordedInTheModelAndProvenance) {
  MapFitCommandOptions options;
  options.runs = *runs_;
  options.fix = {"C3=-4000"};
  options.output.output_path = Path("held.json");
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunMapFit(options, out), 0) << cerr.text() << out.str();
  const auto document = ReadDocument(Path("held.json"), "orifice-model", 1);
  ASSERT_TRUE(document.has_value()) << document.error().message;
  EXPECT_EQ((*document)["coefficients"]["C3"].get<double>(), -4000.0);
  EXPECT_EQ((*document)["fixed"]["C3"].get<double>(), -4000.0);
  EXPECT_EQ((*document)["stderr"]["C3"].get<double>(), 0.0);
  EXPECT_GT((*document)["stderr"]["C2"].get<double>(), 0.0);
  EXPECT_EQ((*document)["provenance"]["options"]["fix"], nlohmann::json::array({"C3=-4000"}));
  EXPECT_EQ((*document)["fit"]["identifiability"]["singular_values"].size(), 5u);
  EXPECT_NE(out.str().find("  C3      -4.000000e+03        fixed  1/m\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("all 5 free coefficients determined"), std::string::npos) << out.str();
}

// Bench recordings of a law outside eq 3.8 (laminar-turbulent transition and leakage) whose best
// optimum is degenerate: the default fit writes the reduced model and says what it removed.
TEST_F(FitCommandTest, ADegenerateBestOptimumWritesAReducedModelAndSaysSo) {
  const testing::SpoolLawBench bench;
  std::ofstream(Path("bench.csv")) << bench.Recording();
  MapFitCommandOptions options;
  options.runs = {Path("bench.csv")};
  options.output.output_path = Path("bench_model.json");
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunMapFit(options, out), 0) << cerr.text() << out.str();
  const std::string reason =
      "the data do not determine every coefficient: singular value ratio 1.48e-08 < 1e-07 along "
      "+1.00 C2 at the optimum of thesis S0 (Sec. 3.2.3), scaled";
  EXPECT_EQ(cerr.text(),
            "valvemap fit: warning: degenerate best optimum resolved (reduced, curve-fit "
            "route (eqs 3.5-3.7)): " +
                reason + "\n");
  EXPECT_NE(out.str().find("Resolution: every start's optimum is degenerate (" + reason +
                           "); reduced model with C2, C3 removed (held at 0), from curve-fit route "
                           "(eqs 3.5-3.7)\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("  C2       0.000000e+00      removed  m^2/(s Pa^1.5)\n"), std::string::npos);
  const std::string text = ReadAll(Path("bench_model.json"));
  EXPECT_EQ(text.find("null"), std::string::npos)  // a NaN would be written as null
      << text.substr(text.find("null") > 200 ? text.find("null") - 200 : 0, 260);
  const auto document = ReadDocument(Path("bench_model.json"), "orifice-model", 1);
  ASSERT_TRUE(document.has_value()) << document.error().message;
  const auto& resolution = (*document)["fit"]["resolution"];
  EXPECT_EQ(resolution["kind"], "reduced");
  EXPECT_EQ(resolution["start"], "curve-fit route (eqs 3.5-3.7)");
  EXPECT_EQ(resolution["removed"], nlohmann::json::array({"C2", "C3"}));
  EXPECT_EQ(resolution["reason"], reason);
  EXPECT_EQ((*document)["removed"], nlohmann::json::array({"C2", "C3"}));
  EXPECT_EQ((*document)["fit"]["status"], "converged");
  // The model read back evaluates the reduced law exactly: no C2 e^{C3 x} term.
  const auto model = ReadOrificeModel(Path("bench_model.json"));
  ASSERT_TRUE(model.has_value());
  const auto& c = model->model.c;
  EXPECT_EQ(c[1], 0.0);
  EXPECT_EQ(c[2], 0.0);
  constexpr double kX_m = 1.1e-3, kDp_Pa = 2e6;
  EXPECT_EQ(model->model.Flow(kX_m, kDp_Pa),
            (c[0] * kDp_Pa + c[3] + c[4] * std::exp(c[5] * kX_m)) * kX_m * std::sqrt(kDp_Pa));
}

TEST_F(FitCommandTest, InvertReturnsTheOpeningThatGivesTheFlow) {
  FitModel("inv_model.json");
  CerrCapture cerr;
  auto model = ReadOrificeModel(Path("inv_model.json"));
  ASSERT_TRUE(model.has_value());
  constexpr double kX_m = 2.0e-3, kDp_Pa = 4e6;
  const double q = model->model.Flow(kX_m, kDp_Pa);
  InvertCommandOptions invert;
  invert.model_path = Path("inv_model.json");
  invert.q = q * 6e4;  // L/min
  invert.q_unit = "L/min";
  invert.dp = 4.0;
  invert.dp_unit = "MPa";
  invert.output.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunInvert(invert, out), 0) << cerr.text();
  const auto document = nlohmann::json::parse(out.str());
  // The runtime's Newton/bisection stops within 4 round-offs of x; allow 1e-9 relative.
  constexpr double kInverseTolerance = 1e-9;
  EXPECT_TRUE(testing::IsNearRelative(document["x_m"].get<double>(), kX_m, kInverseTolerance, "x_m"));
  EXPECT_EQ(document["solver"], "vm_spool_from_flow (lib/runtime)");
  // The opening's 95 % band from the model's covariance (orifice/map_uncertainty.h), here at the
  // inverted opening itself.
  const Expected<std::optional<Matrix6>> covariance = ModelCovariance(*model, invert.model_path);
  ASSERT_TRUE(covariance.has_value() && covariance->has_value());
  const std::optional<double> band =
      SpoolHalfWidth95(model->model, **covariance, document["x_m"].get<double>(), kDp_Pa);
  ASSERT_TRUE(band.has_value());
  EXPECT_GT(*band, 0.0);
  EXPECT_DOUBLE_EQ(document["x_half_width_95_m"].get<double>(), *band);
}

TEST_F(FitCommandTest, InvertRefusesAMalformedCovariance) {
  FitModel("inv_bad_model.json");
  nlohmann::json model = nlohmann::json::parse(ReadAll(Path("inv_bad_model.json")));
  model["covariance"][0][1] = "x";
  std::ofstream(Path("inv_bad_model.json")) << model.dump();
  InvertCommandOptions invert;
  invert.model_path = Path("inv_bad_model.json");
  invert.q = 10.0;
  invert.q_unit = "L/min";
  invert.dp = 4.0;
  invert.dp_unit = "MPa";
  std::ostringstream out;
  CerrCapture cerr;
  EXPECT_EQ(RunInvert(invert, out), 3);
  EXPECT_EQ(cerr.text(), "valvemap invert: " + invert.model_path +
                             ": covariance: expected a symmetric 6 x 6 array of finite numbers (C1..C6, SI) or null\n");
}

TEST_F(FitCommandTest, PredictAddsModelFlowAndRsreColumns) {
  FitModel("pred_model.json");
  CerrCapture cerr;
  PredictCommandOptions predict;
  predict.model_path = Path("pred_model.json");
  predict.run_path = runs_->back();
  predict.output_path = Path("predicted.csv");
  std::ostringstream out;
  ASSERT_EQ(RunPredict(predict, out), 0) << cerr.text();
  const std::string csv = ReadAll(Path("predicted.csv"));
  EXPECT_NE(csv.find(",q_model [L/min],rsre_pct\n"), std::string::npos);
  EXPECT_NE(out.str().find("mean %RSRE"), std::string::npos);
}

// predict with the flow from displacement, under the true law of an eq 3.8 cylinder run: the
// rows compare the map with the displacement flow, whose noise (the LVDT's through the chosen
// window: 0.005 L/min) is 0.07 % of the smallest flow (7.4 L/min): a mean under 0.1 % and,
// over about 2000 samples, a maximum within 0.5 % (7 sigma).
TEST_F(FitCommandTest, PredictAgainstTheFlowFromDisplacement) {
  ModifiedOrifice truth;
  truth.c = thesis::kOptimizedCoefficients;
  truth.domain = {0.0, 4e-3, 0.0, 7e6, 0.0, 1e-3};
  std::ofstream(Path("truth.json")) << SerializeDocument(OrificeModelDocument(truth)).value();
  std::ofstream(Path("cylinder_run.csv")) << testing::Eq38CylinderRuns(truth.c).front();
  PredictCommandOptions predict;
  predict.model_path = Path("truth.json");
  predict.run_path = Path("cylinder_run.csv");
  predict.output_path = Path("cylinder_predicted.csv");
  predict.flow_source.displacement_column = "cyl";
  std::ostringstream out;
  CerrCapture cerr;
  ASSERT_EQ(RunPredict(predict, out), 0) << cerr.text();
  const std::string csv = ReadAll(Path("cylinder_predicted.csv"));
  EXPECT_NE(csv.find("# flow_source: {\"kind\":\"displacement\""), std::string::npos);
  EXPECT_NE(csv.find(",q_displacement [m^3/s],q_model [L/min],rsre_pct\n"), std::string::npos);
  double mean_pct = 0.0, max_pct = 0.0;
  ASSERT_EQ(std::sscanf(out.str().substr(out.str().find("mean %RSRE")).c_str(), "mean %%RSRE %lf %%, max %lf %%",
                        &mean_pct, &max_pct),
            2)
      << out.str();
  EXPECT_LT(mean_pct, 0.1);
  EXPECT_LT(max_pct, 0.5);
  EXPECT_NE(out.str().find("Flow from displacement"), std::string::npos);
}

}  // namespace
}  // namespace valvemap

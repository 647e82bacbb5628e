// sysid design and valvemap export through their Run... functions (the controller-export acceptance): the controller
// document's fields for the thesis's corner plants, the header and golden vectors, exit codes
// and pinned messages for bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "design/thesis_controller.h"
#include "orifice/orifice_model_file.h"
#include "runtime/test/runtime_fixture.h"
#include "stage/thesis_parameters.h"
#include "stream_capture.h"
#include "sysid/design_command.h"
#include "thesis_plant_document.h"
#include "tolerance.h"
#include "valvemap/export_command.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

constexpr double kThesisTolerance = 0.01;  // the controller-export acceptance: the thesis's table to 1 %

class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() / ("valvemap_artefacts_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& content) const {
    const std::string file = Path(name);
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

using testing::ReadAll;
using testing::ThesisPlantDocument;

TEST(DesignCommandTest, ThesisCornerPlantsReproduceTheTable) {
  TempDir dir;
  DesignCommandOptions options;
  options.plant_path = dir.Write("plant.json", ThesisPlantDocument());
  options.design.reference_plant_gain = thesis::kReferencePlantGain;
  options.design.loop_gain_V_per_m = thesis::kReferenceLoopGain_V_per_m;
  options.output.output_path = dir.Path("controller.json");
  options.output.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunDesign(options, out), 0);
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["schema"], "valvemap/controller/1");
  EXPECT_EQ(doc["loop_gain"].get<double>(), thesis::kReferenceLoopGain_V_per_m);
  EXPECT_TRUE(
      IsNearRelative(doc["dominant_pole_rad_s"], thesis::kReferenceDominantPole_rad_s, kThesisTolerance, "pole"));
  EXPECT_TRUE(IsNearRelative(doc["settling_time_s"], thesis::kReferenceSettlingTime_s, kThesisTolerance, "settling"));
  const auto& model = doc["reference_model"];
  EXPECT_TRUE(IsNearRelative(model["numerator"][0], 3303.0, kThesisTolerance, "numerator"));
  EXPECT_EQ(model["denominator"][0].get<double>(), 1.0);
  EXPECT_TRUE(IsNearRelative(model["denominator"][1], thesis::kReducedDenominatorPrinted[1], kThesisTolerance, "a1"));
  EXPECT_TRUE(IsNearRelative(model["denominator"][2], thesis::kReducedDenominatorPrinted[2], kThesisTolerance, "a0"));
  ASSERT_EQ(doc["corners"].size(), 2u);
  for (const auto& corner : doc["corners"]) {
    EXPECT_LT(corner["dominant_pole_rad_s"].get<double>(), 0.0);
    EXPECT_GT(corner["settling_time_s"].get<double>(), 0.0);
  }
  EXPECT_EQ(ReadAll(options.output.output_path), out.str()) << "-o writes the same document";
}

TEST(DesignCommandTest, BadInputExitCodes) {
  TempDir dir;
  DesignCommandOptions options;
  options.plant_path =
      dir.Write("plant.json", R"({"schema": "valvemap/valve-plant/1", "corners": [{"numerator": [1]}]})");
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunDesign(options, out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "sysid design: " + options.plant_path + ": corners/0/denominator: expected a non-empty array of numbers\n");
  options.plant_path = dir.Write("plant2.json", ThesisPlantDocument());
  options.design.pole_rad_s = 2;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunDesign(options, out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "sysid design: --pole: expected a negative pole in rad/s, got 2\n");
}

TEST(ExportCommandTest, HeaderGoldenAndSummary) {
  TempDir dir;
  const std::string model = dir.Write("model.json", OrificeModelDocument(testing::ThesisOrifice()).dump());
  ExportCommandOptions options;
  options.export_options.model_path = model;
  options.export_options.prefix = "arm";
  options.header_path = dir.Path("arm_params.h");
  options.golden_path = dir.Path("golden.txt");
  options.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunExport(options, out), 0);
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["schema"], "valvemap/export/1");
  // The thesis map rises with the opening over the whole 0..4 mm: no cut.
  EXPECT_EQ(doc["spool_max_m"].get<double>(), thesis::kSpoolSaturation_m);
  EXPECT_FALSE(doc["monotone_branch_cut"].get<bool>());
  const std::string header = ReadAll(options.header_path);
  EXPECT_NE(header.find("#ifndef ARM_PARAMS_H"), std::string::npos);
  EXPECT_NE(header.find("static const vm_valve_map arm_map ="), std::string::npos);
  EXPECT_NE(header.find("sha256 " + doc["provenance"]["inputs"][0]["sha256"].get<std::string>()), std::string::npos);
  EXPECT_EQ(header.find("arm_zone"), std::string::npos) << "no zone given, none exported";
  EXPECT_NE(ReadAll(options.golden_path).find("\ninverse "), std::string::npos);
}

// The command limit [m] written in the header's spool controller.
double HeaderCommandLimit_m(const std::string& header) {
  const std::size_t end = header.find("}; /* command limit [m] */");
  const std::size_t begin = header.rfind(' ', end);
  return std::stod(header.substr(begin + 1, end - begin - 1));
}

// --main-stage: an identified spool travel (3.5 mm) under the map's monotone range (the thesis map
// rises over its whole 0..4 mm) caps the controller's command limit; a document without one
// leaves the map's range.
TEST(ExportCommandTest, MainStageSpoolTravelCapsTheCommandLimit) {
  TempDir dir;
  DesignCommandOptions design;
  design.plant_path = dir.Write("plant.json", ThesisPlantDocument());
  design.output.output_path = dir.Path("controller.json");
  std::ostringstream designed;
  ASSERT_EQ(RunDesign(design, designed), 0);
  constexpr double kTravel_m = 3.5e-3;
  const nlohmann::json main = {{"schema", "valvemap/main-stage/1"}, {"m_kg", 0.2174},
                               {"beta_Ns_per_m", 18165.0},          {"k_N_per_m", 3720.0},
                               {"pilot_area_m2", 2.54e-4},          {"spool_limit_m", kTravel_m}};
  ExportCommandOptions options;
  options.export_options.model_path = dir.Write("model.json", OrificeModelDocument(testing::ThesisOrifice()).dump());
  options.export_options.controller_path = design.output.output_path;
  options.header_path = dir.Path("valve_params.h");
  std::ostringstream out;
  ASSERT_EQ(RunExport(options, out), 0);
  EXPECT_TRUE(IsNearRelative(HeaderCommandLimit_m(ReadAll(options.header_path)), thesis::kSpoolSaturation_m, 1e-6,
                             "map range [m]"));
  options.export_options.main_stage_path = dir.Write("main.json", main.dump());
  ASSERT_EQ(RunExport(options, out), 0);
  EXPECT_TRUE(IsNearRelative(HeaderCommandLimit_m(ReadAll(options.header_path)), kTravel_m, 1e-6, "travel [m]"));
  nlohmann::json unidentified = main;
  unidentified["spool_limit_m"] = nullptr;
  options.export_options.main_stage_path = dir.Write("main-unidentified.json", unidentified.dump());
  ASSERT_EQ(RunExport(options, out), 0);
  EXPECT_TRUE(IsNearRelative(HeaderCommandLimit_m(ReadAll(options.header_path)), thesis::kSpoolSaturation_m, 1e-6,
                             "map range [m]"));
}

// --meter-out: the meter-out edge's own map goes into vm_metering.meter_out (its own opening
// range: the thesis map rises over its whole domain, so up to that domain's x_max) and into the
// golden vectors; without it a warning says that meter-out reuses the meter-in map.
TEST(ExportCommandTest, MeterOutOwnMapAndTheReuseWarning) {
  TempDir dir;
  ModifiedOrifice meter_out = testing::ThesisOrifice();
  meter_out.branch = OrificeBranch::kNegative;
  meter_out.domain = {1.2e-3, 2.9e-3, 0.4e6, 5.0e6, 1e-5, 3e-4};
  ExportCommandOptions options;
  options.export_options.model_path = dir.Write("model.json", OrificeModelDocument(testing::ThesisOrifice()).dump());
  options.header_path = dir.Path("valve_params.h");
  options.golden_path = dir.Path("golden.txt");
  options.json = true;
  std::ostringstream reused;
  ::testing::internal::CaptureStderr();
  ASSERT_EQ(RunExport(options, reused), 0);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: warning: no --meter-out model: the meter-out edge (A->T) reuses the meter-in map "
            "(thesis Sec. 5.3) with a bias of 0 m; fit the retraction runs with valvemap fit --edge AT and give "
            "--meter-out\n");
  EXPECT_FALSE(nlohmann::json::parse(reused.str())["meter_out_own_map"].get<bool>());
  EXPECT_NE(ReadAll(options.header_path).find("(same map, measured on the\n * positive side)"), std::string::npos);

  options.export_options.meter_out_model_path = dir.Write("model_at.json", OrificeModelDocument(meter_out).dump());
  std::ostringstream own;
  ::testing::internal::CaptureStderr();
  ASSERT_EQ(RunExport(options, own), 0);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  const nlohmann::json doc = nlohmann::json::parse(own.str());
  EXPECT_TRUE(doc["meter_out_own_map"].get<bool>());
  EXPECT_EQ(doc["meter_out_spool_max_m"].get<double>(), meter_out.domain.x_max_m);
  EXPECT_EQ(doc["meter_out_bias_m"].get<double>(), 0.0);
  EXPECT_EQ(doc["provenance"]["inputs"][1]["file"], options.export_options.meter_out_model_path);
  EXPECT_NE(ReadAll(options.header_path).find("the meter-out edge's own map"), std::string::npos);
  // The first meter-out record: the middle of the first of 12 cells over 1.2..2.9 mm and
  // 0.4..5 MPa, with the thesis map's flow there (eq 3.8).
  const std::string golden = ReadAll(options.golden_path);
  const std::size_t at = golden.find("meter_out_flow ");
  ASSERT_NE(at, std::string::npos);
  double x = 0, dp = 0, q = 0;
  ASSERT_EQ(std::sscanf(golden.c_str() + at, "meter_out_flow %lf %lf %lf", &x, &dp, &q), 3);
  constexpr double kPrinted = 1e-15;  // %.17g round trip
  EXPECT_TRUE(IsNearRelative(x, 1.2e-3 + 1.7e-3 * 0.5 / 12, kPrinted, "x [m]"));
  EXPECT_TRUE(IsNearRelative(dp, 0.4e6 + 4.6e6 * 0.5 / 12, kPrinted, "dP [Pa]"));
  EXPECT_TRUE(IsNearRelative(q, meter_out.Flow(x, dp), kPrinted, "Q [m^3/s]"));
  EXPECT_NE(golden.find("\nmeter_out_inverse "), std::string::npos);
}

// --adapt: the online map update's settings in the header and the summary; a map the update
// cannot start from (C2 = 0) and a bound that is no fraction are refused with their messages.
TEST(ExportCommandTest, AdaptWritesTheUpdateSettingsAndRefusesWhatTheRuntimeWould) {
  TempDir dir;
  ExportCommandOptions options;
  options.export_options.model_path = dir.Write("model.json", OrificeModelDocument(testing::ThesisOrifice()).dump());
  options.export_options.meter_out_model_path = options.export_options.model_path;
  options.header_path = dir.Path("valve_params.h");
  options.json = true;
  options.adapt = true;
  options.adapt_bound = "15%";
  options.adaptation.forgetting = 0.999;
  std::ostringstream out;
  ASSERT_EQ(RunExport(options, out), 0);
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  EXPECT_EQ(doc["map_update"]["bound"].get<double>(), 0.15);
  EXPECT_EQ(doc["map_update"]["forgetting"].get<double>(), 0.999);
  EXPECT_EQ(doc["map_update"]["steady_window_s"].get<double>(), 0.05);
  EXPECT_EQ(doc["provenance"]["options"]["adapt"]["bound"].get<double>(), 0.15);
  EXPECT_NE(ReadAll(options.header_path)
                .find("static const vm_map_update_config valve_map_update_config = {0.999, 0.14999999999999999, "
                      "0.0001, 1.0, 0.0001};"),
            std::string::npos);

  options.adapt_bound = "15";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunExport(options, out), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: --adapt-bound: expected a fraction in (0, 1), e.g. 20%\n");
  options.adapt_bound = "a fifth";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunExport(options, out), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: --adapt-bound: expected a fraction (0.2) or a percentage (20%), got \"a fifth\"\n");

  options.adapt_bound = "20%";
  ModifiedOrifice no_c2 = testing::ThesisOrifice();
  no_c2.c[1] = 0.0;
  options.export_options.meter_out_model_path = dir.Write("model_at.json", OrificeModelDocument(no_c2).dump());
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunExport(options, out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: " + options.export_options.meter_out_model_path +
                ": the online map update cannot start from this map (it needs C1, C2, C4, C5 nonzero, a domain "
                "with dP_min > 0 and Q_max > 0, and the flow rising with the opening)\n");
}

TEST(ExportCommandTest, BadInputExitCodes) {
  TempDir dir;
  ExportCommandOptions options;
  options.export_options.model_path = dir.Write("model.json", OrificeModelDocument(testing::ThesisOrifice()).dump());
  options.header_path = dir.Path("valve_params.h");
  options.export_options.prefix = "3d";
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunExport(options, out), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: --prefix: expected a C identifier (letters, digits, _), got \"3d\"\n");
  options.export_options.prefix = "valve";
  options.export_options.zone_path =
      dir.Write("zone.json", R"({"schema": "valvemap/zone/1", "axes": ["x_m", "dp_Pa"], "empty": false})");
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunExport(options, out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap export: " + options.export_options.zone_path +
                ": axes: expected [\"dp_Pa\", \"q_m3_per_s\"] (the runtime checks (dP, Q); make the zone with "
                "--axes dp,q)\n");
  EXPECT_FALSE(std::filesystem::exists(options.header_path)) << "nothing written on failure";
}

}  // namespace
}  // namespace valvemap

// valvemap info through its Run... function and the tool's dispatch: exit codes, the JSON
// fields, the table, -o, --help (the log-ingestion acceptance).
#include "valvemap/info_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tolerance.h"
#include "tool_run.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// Certified values of data/example/static_test.csv (data/example/README.md) are exact decimals;
// reading them costs a few ulp, and the mean of 400 samples a few more.
constexpr double kDecimalTolerance = 1e-14;
const std::string kExample = std::string(VALVEMAP_SOURCE_DIR) + "/data/example/static_test.csv";

class TempDir {
 public:
  TempDir() : path_(std::filesystem::temp_directory_path() / ("valvemap_info_test_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& content) const {
    const std::string file = (path_ / name).string();
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

InfoOptions JsonInfo(std::vector<std::string> files) {
  InfoOptions options;
  options.files = std::move(files);
  options.output.json = true;
  return options;
}

TEST(InfoCommand, JsonReportsTheCertifiedValuesOfTheExample) {
  std::ostringstream out;
  ASSERT_EQ(RunInfo(JsonInfo({kExample}), out), 0);
  const nlohmann::json document = nlohmann::json::parse(out.str());
  EXPECT_EQ(document["schema"], "valvemap/info/1");
  EXPECT_EQ(document["provenance"]["tool"], "valvemap info");
  EXPECT_EQ(document["provenance"]["inputs"][0]["file"], kExample);
  EXPECT_EQ(document["provenance"]["inputs"][0]["sha256"].get<std::string>().size(), 64u);

  const nlohmann::json& file = document["files"][0];
  EXPECT_EQ(file["rows"], 400);
  EXPECT_EQ(file["dropped_rows"], 0);
  EXPECT_TRUE(IsNearRelative(file["duration_s"], 3.99, kDecimalTolerance, "duration [s]"));
  EXPECT_TRUE(IsNearRelative(file["sample_rate_hz"], 100.0, kDecimalTolerance, "rate [Hz]"));
  EXPECT_EQ(file["metadata"][0]["key"], "supply_pressure");
  EXPECT_TRUE(
      IsNearRelative(file["metadata"][0]["value_si"], 650 * 6894.757293168361, kDecimalTolerance, "supply [Pa]"));
  EXPECT_EQ(file["metadata"][0]["si_unit"], "Pa");

  const nlohmann::json& columns = file["columns"];
  ASSERT_EQ(columns.size(), 8u);  // 7 written + dp = p1 - p2
  const nlohmann::json& spool = columns[1];
  EXPECT_EQ(spool["header"], "spool [mm]");
  EXPECT_EQ(spool["role"], "x");
  EXPECT_EQ(spool["unit"], "mm");
  EXPECT_EQ(spool["si_unit"], "m");
  EXPECT_TRUE(IsNearRelative(spool["min_si"], 1.4e-3, kDecimalTolerance, "x min [m]"));
  EXPECT_TRUE(IsNearRelative(spool["max_si"], 2.6e-3, kDecimalTolerance, "x max [m]"));
  EXPECT_TRUE(IsNearRelative(spool["mean_si"], 2.0e-3, kDecimalTolerance, "x mean [m]"));
  const nlohmann::json& command = columns[5];
  EXPECT_EQ(command["role"], "v");
  EXPECT_TRUE(IsNearRelative(command["mean_si"], 5.0, kDecimalTolerance, "v mean [V]"));
  EXPECT_EQ(columns[6]["header"], "T [°C]");
  EXPECT_EQ(columns[6]["role"], "temp");
  EXPECT_EQ(columns[6]["si_unit"], "degC");
  EXPECT_EQ(columns[7]["header"], "dp = p1 - p2");
  EXPECT_EQ(columns[7]["role"], "dp");
}

TEST(InfoCommand, TablePrintsEveryNumberWithItsUnit) {
  InfoOptions options;
  options.files = {kExample};
  std::ostringstream out;
  ASSERT_EQ(RunInfo(options, out), 0);
  const std::string table = out.str();
  EXPECT_NE(table.find("  rows         400 (0 dropped)\n"), std::string::npos) << table;
  EXPECT_NE(table.find("  time         0 s to 3.99 s (3.99 s), sample rate 100 Hz\n"), std::string::npos) << table;
  EXPECT_NE(table.find("  # supply pressure: 650 psi  (= 4.48159e+06 Pa)\n"), std::string::npos) << table;
  EXPECT_NE(table.find("spool [mm]    x     mm     0.0014 m"), std::string::npos) << table;
  EXPECT_NE(table.find("T [°C]        temp  °C     36 degC"), std::string::npos) << table;
}

TEST(InfoCommand, OverridesApplyAndAreRecordedInProvenance) {
  TempDir dir;
  const std::string file = dir.Write("rig.csv", "t [s],lvdt2,stroke [mm]\n0,250,1\n1,500,2\n");
  InfoOptions options = JsonInfo({file});
  options.ingest.columns = {"x=lvdt2"};
  options.ingest.units = {"x=um"};
  std::ostringstream out;
  ASSERT_EQ(RunInfo(options, out), 0);
  const nlohmann::json document = nlohmann::json::parse(out.str());
  const nlohmann::json& spool = document["files"][0]["columns"][1];
  EXPECT_EQ(spool["role"], "x");
  EXPECT_EQ(spool["unit"], "");
  EXPECT_EQ(spool["unit_used"], "um");
  EXPECT_TRUE(IsNearRelative(spool["max_si"], 500e-6, kDecimalTolerance, "x max [m]"));
  EXPECT_EQ(document["provenance"]["options"]["column"][0], "x=lvdt2");
  EXPECT_EQ(document["provenance"]["options"]["unit"][0], "x=um");
}

TEST(InfoCommand, OutputFileHoldsTheSameDocumentAndRunsAreReproducible) {
  TempDir dir;
  ::setenv("SOURCE_DATE_EPOCH", "1765550000", 1);
  InfoOptions options = JsonInfo({kExample});
  options.output.output_path = dir.Path("info.json");
  std::ostringstream first;
  std::ostringstream second;
  ASSERT_EQ(RunInfo(options, first), 0);
  ASSERT_EQ(RunInfo(options, second), 0);
  ::unsetenv("SOURCE_DATE_EPOCH");
  EXPECT_EQ(first.str(), second.str());
  std::ifstream written(options.output.output_path);
  std::stringstream content;
  content << written.rdbuf();
  EXPECT_EQ(content.str(), first.str());
}

TEST(InfoCommand, BadInputIsExitThreeAndWritesNothing) {
  TempDir dir;
  const std::string bad = dir.Write("bad.csv", "t [s],x [mm]\n0,1\n1,abc\n");
  InfoOptions options = JsonInfo({kExample, bad});
  options.output.output_path = dir.Path("info.json");
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunInfo(options, out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap info: " + bad + ":3:3: expected a number, got \"abc\"\n");
  EXPECT_TRUE(out.str().empty());
  EXPECT_FALSE(std::filesystem::exists(options.output.output_path));

  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunInfo(JsonInfo({dir.Path("missing.csv")}), out), 3);
  ::testing::internal::GetCapturedStderr();
}

TEST(InfoCommand, ShowsTheAliasOrWordsThatGaveEachRole) {
  TempDir dir;
  const std::string rig = dir.Write(
      "rig.csv",
      "Time [s],LVDT spool [mm],Cyl LVDT [mm],Oil temp [degC],Pilot pressure [bar]\n0,1,2,40,3\n1,1,2,40,3\n");
  std::ostringstream json;
  ASSERT_EQ(RunInfo(JsonInfo({rig}), json), 0);
  const nlohmann::json document = nlohmann::json::parse(json.str());
  const nlohmann::json& columns = document["files"][0]["columns"];
  ASSERT_EQ(columns.size(), 5u);
  const std::vector<std::pair<std::string, std::string>> expected = {{"t", "alias \"Time\""},
                                                                     {"x", "words \"lvdt\", \"spool\""},
                                                                     {"cyl", "words \"cyl\", \"lvdt\""},
                                                                     {"temp", "words \"oil\", \"temp\""}};
  for (std::size_t c = 0; c < expected.size(); ++c) {
    EXPECT_EQ(columns[c]["role"], expected[c].first) << c;
    EXPECT_EQ(columns[c]["role_from"], expected[c].second) << c;
  }
  EXPECT_TRUE(columns[4]["role"].is_null());  // "pilot" is in no rule
  EXPECT_EQ(columns[4]["role_from"], "");

  InfoOptions table_options;
  table_options.files = {rig};
  std::ostringstream table;
  ::testing::internal::CaptureStderr();  // the unit-less warnings
  ASSERT_EQ(RunInfo(table_options, table), 0);
  ::testing::internal::GetCapturedStderr();
  EXPECT_NE(table.str().find("  header                role  unit  min        max        mean       role from\n"),
            std::string::npos)
      << table.str();
  EXPECT_NE(table.str().find(
                "  Cyl LVDT [mm]         cyl   mm    0.002 m    0.002 m    0.002 m    words \"cyl\", \"lvdt\"\n"),
            std::string::npos)
      << table.str();
  EXPECT_NE(table.str().find("  Pilot pressure [bar]  -     bar   300000 Pa  300000 Pa  300000 Pa  -\n"),
            std::string::npos)
      << table.str();
}

TEST(InfoCommand, HeaderNamingTwoRolesIsExitThreeNamingTheFlags) {
  TempDir dir;
  const std::string file = dir.Write("two.csv", "t [s],Supply pressure A [bar]\n0,1\n");
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunInfo(JsonInfo({file}), out), 3);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap info: " + file +
                ":1:7: header \"Supply pressure A [bar]\" names more than one role: 'p1' (words \"pressure\", "
                "\"a\"), 'ps' (words \"supply\", \"pressure\"); choose one with --column p1=\"Supply pressure A "
                "[bar]\" or --column ps=\"Supply pressure A [bar]\"\n");
  EXPECT_TRUE(out.str().empty());
}

TEST(InfoCommand, WarningsGoToStderr) {
  TempDir dir;
  const std::string file = dir.Write("gaps.csv", "t [s],x\n0,1\n1,\n2,3\n");
  InfoOptions options = JsonInfo({file});
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  ASSERT_EQ(RunInfo(options, out), 0);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap info: warning: " + file + ": column \"x\" has no unit; assuming m (SI)\n" +
                "valvemap info: warning: " + file + ": dropped 1 row with an empty or NaN cell (first at line 3)\n");
  EXPECT_EQ(nlohmann::json::parse(out.str())["files"][0]["rows"], 2);
}

TEST(InfoCommand, BadFlagValueIsExitTwo) {
  InfoOptions options = JsonInfo({kExample});
  options.ingest.columns = {"spool=x"};
  std::ostringstream out;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunInfo(options, out), 2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(),
            "valvemap info: --column: unknown role \"spool\" in \"spool=x\" (roles: t, x, dp, p1, "
            "p2, ps, pt, q, v, temp, theta, cyl, theta_d, x_cmd)\n");
}

int RunValvemap(std::vector<std::string> args) {
  return testing::RunToolOn({"valvemap", "test", {SetupInfoCommand}}, std::move(args));
}

TEST(InfoCommand, HelpWorksAndFlagsParse) {
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunValvemap({"info", "--help"}), 0);
  const std::string help = ::testing::internal::GetCapturedStdout();
  for (const std::string flag : {"--column", "--unit", "--strict", "--json", "--output"}) {
    EXPECT_NE(help.find(flag), std::string::npos) << flag << " missing from\n" << help;
  }
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunValvemap({"help", "info"}), 0);
  ::testing::internal::GetCapturedStdout();

  // Repeated --column / --unit each take one value; the file after them is still the FILE.
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunValvemap(
                {"info", "--unit", "q=lpm", "--unit", "x=mm", "--column", "v=cmd [V]", "--strict", "--json", kExample}),
            0);
  const nlohmann::json document = nlohmann::json::parse(::testing::internal::GetCapturedStdout());
  EXPECT_EQ(document["provenance"]["options"]["unit"].size(), 2u);
  EXPECT_EQ(document["provenance"]["options"]["strict"], true);
}

TEST(InfoCommand, UsageErrorsAreExitTwo) {
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunValvemap({"info"}), 2);  // FILE is required
  EXPECT_EQ(RunValvemap({"info", "--no-such-flag", kExample}), 2);
  EXPECT_EQ(RunValvemap({"inof", kExample}), 2);  // did you mean 'info'?
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("did you mean 'info'?"), std::string::npos);
}

// The Linköping actuator as a big-endian MAT v4 file and as its CSV (data/external/.../
// SOURCE.md): info reports every variable of the MAT-file exactly as the CSV column of its
// name (role, units, range and mean to the last bit); the CSV adds only its sample index k.
TEST(InfoCommand, ActuatorMatEqualsActuatorCsvColumnByColumn) {
  const std::string dir = std::string(VALVEMAP_SOURCE_DIR) + "/data/external/hydraulic-actuator-sjoberg/";
  std::ostringstream mat_out, csv_out;
  ASSERT_EQ(RunInfo(JsonInfo({dir + "actuator.mat"}), mat_out), 0);
  ASSERT_EQ(RunInfo(JsonInfo({dir + "actuator.csv"}), csv_out), 0);
  const nlohmann::json mat = nlohmann::json::parse(mat_out.str())["files"][0];
  const nlohmann::json csv = nlohmann::json::parse(csv_out.str())["files"][0];
  EXPECT_EQ(mat["rows"], csv["rows"]);
  ASSERT_EQ(mat["columns"].size(), 3u);
  std::vector<std::string> csv_only;
  for (const nlohmann::json& column : csv["columns"]) {
    const auto same = std::find_if(mat["columns"].begin(), mat["columns"].end(),
                                   [&](const nlohmann::json& c) { return c["header"] == column["header"]; });
    if (same == mat["columns"].end()) {
      csv_only.push_back(column["header"]);
      continue;
    }
    for (const char* field : {"role", "unit", "unit_used", "si_unit", "min_si", "max_si", "mean_si"}) {
      EXPECT_EQ((*same)[field], column[field]) << column["header"] << " " << field;
    }
    EXPECT_EQ((*same)["variable"], column["header"]);  // one vector per signal, named by it
  }
  EXPECT_EQ(csv_only, std::vector<std::string>{"k"});

  // The table names the variable each column came from.
  InfoOptions table_options;
  table_options.files = {dir + "actuator.mat"};
  std::ostringstream table;
  ASSERT_EQ(RunInfo(table_options, table), 0);
  EXPECT_NE(table.str().find("header  role  unit  min"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("  variable\n"), std::string::npos) << table.str();
}

}  // namespace
}  // namespace valvemap

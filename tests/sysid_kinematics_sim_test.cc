// sysid kinematics on valvesim kinematics' recordings (written as CSV, read back through
// ingestion): the report names what the data do not determine, in exact words, and the
// document marks the same parameters undetermined (no standard error).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/procedures.h"
#include "sysid/kinematics_command.h"

namespace valvemap {
namespace {

TEST(SysidKinematicsSimTest, ReportNamesThePoorlyDeterminedLengths) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "valvemap_sysid_kinematics_sim";
  std::filesystem::remove_all(folder);
  Expected<std::vector<sim::SimulatedRun>> runs =
      sim::SimulateKinematics(sim::SimulationSetup{}, sim::KinematicsOptions{});
  ASSERT_TRUE(runs.has_value());
  Expected<std::vector<std::string>> paths = sim::WriteRuns(*runs, folder.string());
  ASSERT_TRUE(paths.has_value());

  KinematicsFitCommandOptions options;
  options.files = *paths;
  options.output_options.output_path = (folder / "arm.json").string();
  std::ostringstream out;
  ASSERT_EQ(RunKinematicsFit(options, out), 0);
  const std::string table = out.str();
  for (const char* line : {
           "  l_BC: not determined by these recordings (95 % interval +- 1.6 % of its scale 306 mm)\n",
           "  l_AC: not determined by these recordings (95 % interval +- 2.8 % of its scale 345 mm)\n",
           "  LVDT zero: not determined by these recordings (95 % interval +- 1.7 % of its scale 336 mm)\n",
           "  l_AC taken as the longer link: eqs 4.11 and 4.21 are symmetric in l_BC and l_AC, so the recordings "
           "cannot tell which is which\n",
       }) {
    EXPECT_NE(table.find(line), std::string::npos) << line << "\nin\n" << table;
  }
  EXPECT_NE(table.find("  angle offset theta - theta*: 9.7248 deg +- 0.2 deg"), std::string::npos) << table;

  std::ifstream file(options.output_options.output_path);
  const nlohmann::json document = nlohmann::json::parse(file);
  EXPECT_EQ(document["schema"], "valvemap/arm/1");
  EXPECT_EQ(document["undetermined"], nlohmann::json({"l_bc_m", "l_ac_m", "lvdt_zero_m"}));
  EXPECT_TRUE(document["standard_errors"]["l_ac_m"].is_null());
  EXPECT_TRUE(document["standard_errors"]["angle_offset_rad"].is_number());
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace valvemap

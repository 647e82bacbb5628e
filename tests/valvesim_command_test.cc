// valvesim through its Run... functions and the tool's dispatch (the virtual-rig acceptance): the procedures are
// listed by --help, a procedure writes its CSVs and lists them, bad input and usage exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"
#include "tool_run.h"
#include "valvesim/commands.h"

namespace valvemap {
namespace {

const std::filesystem::path kDirectory =
    std::filesystem::temp_directory_path() / ("valvesim_command_test_" + std::to_string(::getpid()));

// The tool as main.cc builds it.
cli::Tool Valvesim() {
  return {
      "valvesim",
      "test",
      {SetupStaticFlowCommand, SetupLowFlowCommand, SetupPrimaryStaticCommand, SetupPrimaryStepCommand,
       SetupPrimaryRampCommand, SetupMainStepCommand, SetupSinusoidCommand, SetupFreqResponseCommand, SetupRigCommand}};
}

// Runs the tool on `args`, returning the exit code and what it printed on stdout.
int RunValvesim(std::vector<std::string> args, std::string* printed) {
  return testing::RunToolOn(Valvesim(), std::move(args), printed);
}

TEST(ValvesimCommand, HelpListsEveryProcedure) {
  std::string printed;
  ASSERT_EQ(RunValvesim({"--help"}, &printed), 0);
  for (const char* procedure : {"static-flow", "low-flow", "primary-static", "primary-step", "primary-ramp",
                                "main-step", "sinusoid", "freq-response"}) {
    EXPECT_NE(printed.find(procedure), std::string::npos) << procedure;
  }
}

TEST(ValvesimCommand, MainStepWritesOneCsvPerTemperature) {
  std::filesystem::remove_all(kDirectory);
  std::string printed;
  ASSERT_EQ(RunValvesim({"main-step", "-o", kDirectory.string(), "--duration-s", "2", "--seed", "5"}, &printed), 0);
  for (const char* name : {"main-step_28.6degC.csv", "main-step_29.4degC.csv", "main-step_30.2degC.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(kDirectory / name)) << name;
    EXPECT_NE(printed.find(name), std::string::npos);
  }
  EXPECT_NE(printed.find("201 rows, 2 s"), std::string::npos) << printed;  // 100 Hz over 2 s
  std::filesystem::remove_all(kDirectory);
}

TEST(ValvesimCommand, BadRigFileIsBadInput) {
  std::filesystem::create_directories(kDirectory);
  const std::string rig = (kDirectory / "rig.json").string();
  std::ofstream(rig) << "{\"schema\": \"valvemap/rig/1\", \"arm\": {\"l_ca_m\": -1}}\n";
  MainStepCommandOptions options;
  options.common.output_directory = (kDirectory / "out").string();
  options.common.rig_path = rig;
  std::ostringstream out;
  EXPECT_EQ(RunMainStep(options, out), 3);
  EXPECT_FALSE(std::filesystem::exists(kDirectory / "out"));
  std::filesystem::remove_all(kDirectory);
}

TEST(ValvesimCommand, UsageErrorsExitTwo) {
  std::string printed;
  EXPECT_EQ(RunValvesim({"main-step"}, &printed), 2);  // -o is required
  StaticFlowCommandOptions options;
  options.common.output_directory = kDirectory.string();
  options.procedure.step_duration_s = 1.0;  // the thesis holds each load >= 10 s
  std::ostringstream out;
  EXPECT_EQ(RunStaticFlow(options, out), 2);
}

TEST(ValvesimCommand, RigPrintsTheDefaultDescription) {
  std::string printed;
  ASSERT_EQ(RunValvesim({"rig"}, &printed), 0);
  EXPECT_EQ(printed.rfind("{\n  \"schema\": \"valvemap/rig/1\"", 0), 0u);
}

}  // namespace
}  // namespace valvemap

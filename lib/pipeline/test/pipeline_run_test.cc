// The pipeline runner on stand-in tools (shell scripts named valvemap and sysid that echo their
// arguments): the steps run in order in the work directory with {data} and {work} substituted
// and globs expanded, what they print is shown after their command line, and a failing step
// stops the run with its exit status and the tail of its stderr.
#include "pipeline/pipeline_run.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stream_capture.h"

namespace valvemap::pipeline {
namespace {

namespace fs = std::filesystem;

class PipelineRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(root_);
    fs::create_directories(root_ / "tools");
    fs::create_directories(root_ / "data");
    // valvemap: prints its arguments; writes the file after -o; exits 3 on "bad".
    Write(root_ / "tools" / "valvemap",
          "#!/bin/sh\n"
          "echo \"valvemap $*\"\n"
          "while [ $# -gt 0 ]; do\n"
          "  [ \"$1\" = bad ] && { echo 'run.csv:3:7: expected Q > 0' >&2; exit 3; }\n"
          "  [ \"$1\" = -o ] && { shift; echo made > \"$1\"; }\n"
          "  shift\n"
          "done\n");
    Write(root_ / "tools" / "sysid", "#!/bin/sh\necho \"sysid in $(pwd)\"\n");
    ::chmod((root_ / "tools" / "valvemap").c_str(), 0755);
    ::chmod((root_ / "tools" / "sysid").c_str(), 0755);
    Write(root_ / "data" / "b.csv", "");
    Write(root_ / "data" / "a.csv", "");
  }
  void TearDown() override { fs::remove_all(root_); }

  static void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

  Expected<regress::Pipeline> Run(const std::string& steps, std::string* printed) {
    Write(root_ / "data" / "pipeline.toml", "description = \"test\"\nsteps = [\n" + steps + "]\n");
    PipelineRunOptions options;
    options.description_path = (root_ / "data" / "pipeline.toml").string();
    options.work_dir = (root_ / "work").string();
    options.tools_dir = (root_ / "tools").string();
    std::ostringstream out;
    Expected<regress::Pipeline> run = RunPipeline(options, out);
    *printed = out.str();
    return run;
  }

  const fs::path root_ = fs::temp_directory_path() / ("pipeline_run_test_" + std::to_string(::getpid()));
};

TEST_F(PipelineRunTest, RunsTheStepsInOrderInTheWorkDirectory) {
  std::string printed;
  Expected<regress::Pipeline> run = Run(
      "  [\"valvemap\", \"fit\", \"{data}/*.csv\", \"-o\", \"model.json\"],\n  [\"sysid\", \"design\"],\n", &printed);
  ASSERT_TRUE(run.has_value()) << run.error().message;
  ASSERT_EQ(run->steps.size(), 2u);
  const std::string data = fs::canonical(root_ / "data").string();
  const std::string work = fs::canonical(root_ / "work").string();
  EXPECT_EQ(printed,
            "$ valvemap fit {data}/*.csv -o model.json\n"
            "valvemap fit " +
                data + "/a.csv " + data +
                "/b.csv -o model.json\n\n"
                "$ sysid design\n"
                "sysid in " +
                work + "\n\n");
  EXPECT_EQ(testing::ReadAll((root_ / "work" / "model.json").string()), "made\n");
}

TEST_F(PipelineRunTest, AFailingStepStopsTheRunWithItsExitStatusAndStderr) {
  std::string printed;
  Expected<regress::Pipeline> run = Run("  [\"valvemap\", \"fit\", \"bad\"],\n  [\"sysid\", \"design\"],\n", &printed);
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(run.error().message, (root_ / "data" / "pipeline.toml").string() +
                                     ": step 1 (valvemap fit) failed with exit code 3: run.csv:3:7: expected Q > 0");
  EXPECT_EQ(printed, "$ valvemap fit bad\n");  // the second step never ran
}

TEST_F(PipelineRunTest, AMalformedDescriptionIsBadInputWithItsPlace) {
  std::string printed;
  Expected<regress::Pipeline> run = Run("  [\"rm\", \"-rf\"],\n", &printed);
  ASSERT_FALSE(run.has_value());
  EXPECT_EQ(run.error().message, (root_ / "data" / "pipeline.toml").string() +
                                     ":3:4: expected a tool (valvemap, sysid or valvesim), got \"rm\"");
}

}  // namespace
}  // namespace valvemap::pipeline

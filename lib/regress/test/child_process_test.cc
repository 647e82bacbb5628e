// A step as a child process: exit codes, signals and the time limit that keeps a hung tool from
// stalling a CI run.
#include "regress/child_process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "stream_capture.h"

namespace valvemap::regress {
namespace {

namespace fs = std::filesystem;

class ChildProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  Expected<ChildExit> Run(const std::vector<std::string>& argv, double timeout_s) {
    return RunChildProcess(argv, dir_.string(), (dir_ / "out").string(), (dir_ / "err").string(),
                           {{"VALVEMAP_TEST_VALUE", "42"}}, timeout_s);
  }
  const fs::path dir_ = fs::temp_directory_path() / ("child_process_test_" + std::to_string(::getpid()));
};

TEST_F(ChildProcessTest, ExitCodeOutputEnvironmentAndDirectory) {
  Expected<ChildExit> exit = Run({"/bin/sh", "-c", "echo $VALVEMAP_TEST_VALUE; pwd; exit 3"}, 60.0);
  ASSERT_TRUE(exit.has_value()) << exit.error().message;
  EXPECT_FALSE(exit->ok());
  EXPECT_EQ(exit->exit_code, 3);
  EXPECT_EQ(exit->Describe(), "exit code 3");
  EXPECT_EQ(testing::ReadAll((dir_ / "out").string()), "42\n" + fs::canonical(dir_).string() + "\n");
}

TEST_F(ChildProcessTest, AHungStepIsKilledAtItsLimit) {
  // sleep 60 against a 0.2 s limit: the exit must be the runner's SIGKILL, not the sleep's end.
  Expected<ChildExit> exit = Run({"/bin/sleep", "60"}, 0.2);
  ASSERT_TRUE(exit.has_value()) << exit.error().message;
  EXPECT_TRUE(exit->timed_out);
  EXPECT_FALSE(exit->ok());
  EXPECT_EQ(exit->Describe(), "no exit after the 0.2 s limit (killed)");
}

TEST_F(ChildProcessTest, MissingExecutableIsBadInput) {
  Expected<ChildExit> exit = Run({"/nonexistent/valvemap"}, 60.0);
  ASSERT_FALSE(exit.has_value());
  EXPECT_EQ(exit.error().message, "cannot run /nonexistent/valvemap: No such file or directory");
}

}  // namespace
}  // namespace valvemap::regress

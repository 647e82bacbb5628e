#include "base/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace valvemap {
namespace {

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(WriteFileAtomically, ReplacesTargetAndLeavesNoTemporaryFile) {
  const auto folder = std::filesystem::temp_directory_path() / "valvemap_atomic_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto target = folder / "model.json";
  ASSERT_TRUE(WriteFileAtomically(target.string(), "old").has_value());
  ASSERT_TRUE(WriteFileAtomically(target.string(), "new content\n").has_value());
  EXPECT_EQ(ReadAll(target), "new content\n");
  // Only the target is left in the folder: the temporary was renamed, not copied.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1);
  std::filesystem::remove_all(folder);
}

TEST(WriteFileAtomically, UnwritableFolderIsAnErrorAndWritesNothing) {
  const Expected<void> result = WriteFileAtomically("/nonexistent-folder/x.json", "data");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "cannot write /nonexistent-folder/x.json: No such file or directory");
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-folder/x.json"));
}

}  // namespace
}  // namespace valvemap

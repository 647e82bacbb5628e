// Test helper: simulated rig runs (lib/sim) written as recordings into a fresh temporary folder,
// the way a rig leaves them for the tools to read.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "base/error.h"
#include "sim/procedures.h"

namespace valvemap::testing {

// <temp>/<prefix><name>, emptied: a test's own folder, free of an earlier run's files.
inline std::filesystem::path FreshFolder(const std::string& prefix, const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(folder);
  return folder;
}

// The runs written under `folder` (sim::WriteRuns); the paths, one per run. A failed simulation
// or write fails the calling test.
inline std::vector<std::string> WriteSimulatedRuns(const Expected<std::vector<sim::SimulatedRun>>& runs,
                                                   const std::filesystem::path& folder) {
  EXPECT_TRUE(runs.has_value()) << runs.error().message;
  if (!runs) return {};
  const Expected<std::vector<std::string>> paths = sim::WriteRuns(*runs, folder.string());
  EXPECT_TRUE(paths.has_value()) << paths.error().message;
  return paths ? *paths : std::vector<std::string>{};
}

}  // namespace valvemap::testing

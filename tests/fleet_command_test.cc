// A `valvesim fleet` lot through data/fleet.toml with the real tools: the shards merged give the
// single run's document, table and exit code, and the rejected valves are exactly the lot's
// out-of-tolerance ones (truth.json); a merge short of a shard names it (exit 3).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "stream_capture.h"
#include "valvemap/regress_command.h"
#include "valvesim/commands.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;
using testing::CerrCapture;
using testing::ReadAll;

nlohmann::json WithoutProvenance(const std::string& path) {
  nlohmann::json document = nlohmann::json::parse(ReadAll(path));
  document.erase("provenance");
  document.erase("summary");
  return document;
}

TEST(FleetCommandTest, ShardsMergeToTheSingleRunAndRejectExactlyTheOutOfToleranceValves) {
  const fs::path dir = fs::temp_directory_path() / ("valvemap_fleet_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  FleetCommandOptions fleet;
  fleet.common.seed = 11;
  fleet.common.output_directory = (dir / "lot").string();
  fleet.lot.valves = 12;
  fleet.lot.out_of_tolerance = 4;  // one of each kind of defect
  std::ostringstream written;
  ASSERT_EQ(RunFleet(fleet, written), 0);
  std::vector<std::string> truth;
  const nlohmann::json truth_document = nlohmann::json::parse(ReadAll((dir / "lot" / "truth.json").string()));
  for (const auto& v : truth_document["out_of_tolerance"]) {
    truth.push_back(v["serial"]);
  }
  ASSERT_EQ(truth.size(), 4u);

  RegressCommandOptions options;
  options.manifest_path = std::string(VALVEMAP_SOURCE_DIR) + "/data/fleet.toml";
  options.tools_dir = VALVEMAP_TOOLS_DIR;
  options.data_dir = (dir / "lot").string();
  options.jobs = 2;
  std::vector<int> shard_exits;
  for (int i = 0; i < 2; ++i) {
    options.shard = std::to_string(i) + "/2";
    options.output.output_path = (dir / ("shard_" + std::to_string(i) + ".json")).string();
    std::ostringstream out;
    CerrCapture progress;
    shard_exits.push_back(RunRegress(options, out));
  }
  options.shard = "0/1";
  options.summary = true;
  options.output.output_path = (dir / "single.json").string();
  std::ostringstream single;
  int single_exit = 0;
  {
    CerrCapture progress;
    single_exit = RunRegress(options, single);
  }
  EXPECT_EQ(single_exit, 1);  // rejected valves

  RegressCommandOptions merge;
  merge.merge = {(dir / "shard_1.json").string(), (dir / "shard_0.json").string()};
  merge.summary = true;
  merge.output.output_path = (dir / "all.json").string();
  std::ostringstream merged;
  EXPECT_EQ(RunRegress(merge, merged), single_exit);
  EXPECT_EQ(merged.str(), single.str());
  EXPECT_EQ(WithoutProvenance(merge.output.output_path), WithoutProvenance(options.output.output_path));

  std::vector<std::string> rejected;
  const nlohmann::json merged_document = nlohmann::json::parse(ReadAll(merge.output.output_path));
  for (const auto& r : merged_document["summary"]["rejected"]) {
    rejected.push_back(r["name"]);
  }
  EXPECT_EQ(rejected, truth) << merged.str();

  merge.merge = {(dir / "shard_0.json").string()};
  merge.output.output_path.clear();
  std::ostringstream none;
  CerrCapture errors;
  EXPECT_EQ(RunRegress(merge, none), 3);
  EXPECT_EQ(errors.text(), "valvemap regress: missing shard 1/2 of " + options.manifest_path + "\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace valvemap

// --merge: shards of a template run merged into exactly the document, table and verdicts one
// run of the whole manifest gives; the exact messages for a missing shard, a shard from another
// manifest and a shard given twice.
#include "regress/shard_merge.h"

#include <gtest/gtest.h>

#include "base/sha256.h"
#include "fleet_lot_fixture.h"
#include "regress/regress_record.h"
#include "regress/regress_report.h"

namespace valvemap::regress {
namespace {

using testing::FleetLotFixture;
using testing::RunWithFigures;

constexpr int kShards = 3;

// Ten valves; v03 and v07 outside the limits 0 .. 10 m.
std::map<std::string, double> Figures() {
  std::map<std::string, double> x;
  for (int i = 0; i < 10; ++i) x["v0" + std::to_string(i)] = 1.0 + i;
  x["v03"] = 11.0;
  x["v07"] = -1.0;
  return x;
}

class ShardMergeTest : public ::testing::Test {
 protected:
  ShardMergeTest()
      : lot_({"v05", "v01", "v09", "v00", "v03", "v07", "v02", "v04", "v06", "v08"}),
        manifest_(lot_.Expanded(FleetLotFixture::TemplateText())) {}

  std::vector<ShardDocument> Shards(const Manifest& manifest) const {
    std::vector<ShardDocument> shards;
    for (int i = 0; i < kShards; ++i) {
      const Shard shard{i, kShards};
      shards.push_back({"shard_" + std::to_string(i) + ".json",
                        RegressionDocument(manifest, shard, RunWithFigures(manifest, Figures(), shard))});
    }
    return shards;
  }

  FleetLotFixture lot_;
  Manifest manifest_;
};

TEST_F(ShardMergeTest, MergedShardsAreTheSingleRun) {
  const RegressionResult single = RunWithFigures(manifest_, Figures());
  Expected<nlohmann::ordered_json> merged = MergeShardDocuments(Shards(manifest_));
  ASSERT_TRUE(merged.has_value()) << merged.error().message;
  EXPECT_EQ(merged->dump(), RegressionDocument(manifest_, Shard{}, single).dump());
  EXPECT_EQ((*merged)["failed"], 2);

  Expected<std::unique_ptr<RegressionRecord>> record = ReadRegressionRecord(*merged, "all.json");
  ASSERT_TRUE(record.has_value()) << record.error().message;
  EXPECT_EQ(RegressionTable((*record)->manifest, (*record)->shard, (*record)->run),
            RegressionTable(manifest_, Shard{}, single));
  EXPECT_EQ((*record)->run.failed(), 2);
}

TEST_F(ShardMergeTest, ShardsInAnyOrderMergeAlike) {
  std::vector<ShardDocument> shards = Shards(manifest_);
  std::swap(shards[0], shards[2]);
  EXPECT_EQ(MergeShardDocuments(shards)->dump(), MergeShardDocuments(Shards(manifest_))->dump());
}

TEST_F(ShardMergeTest, AMissingShardIsNamed) {
  std::vector<ShardDocument> shards = Shards(manifest_);
  shards.erase(shards.begin() + 1);
  Expected<nlohmann::ordered_json> merged = MergeShardDocuments(shards);
  ASSERT_FALSE(merged.has_value());
  EXPECT_EQ(merged.error().message, "missing shard 1/3 of fleet.toml");
  EXPECT_EQ(merged.error().kind, Error::Kind::kBadInput);
  shards.pop_back();
  EXPECT_EQ(MergeShardDocuments(shards).error().message, "missing shards 1/3, 2/3 of fleet.toml");
}

TEST_F(ShardMergeTest, AShardGivenTwiceIsNamed) {
  std::vector<ShardDocument> shards = Shards(manifest_);
  shards.push_back(shards[2]);
  shards.back().path = "copy.json";
  EXPECT_EQ(MergeShardDocuments(shards).error().message, "shard 2/3 given twice: shard_2.json and copy.json");
}

TEST_F(ShardMergeTest, AShardOfAnotherManifestIsNamed) {
  const std::string other_text = FleetLotFixture::TemplateText(0.0, 20.0);
  const Manifest other = lot_.Expanded(other_text, "other.toml");
  std::vector<ShardDocument> shards = Shards(manifest_);
  shards[1] = Shards(other)[1];
  const std::string ours = Sha256Hex(manifest_.text).substr(0, 12);
  const std::string theirs = Sha256Hex(other_text).substr(0, 12);
  EXPECT_EQ(MergeShardDocuments(shards).error().message, "shard_1.json: from another manifest: SHA-256 " + theirs +
                                                             " of other.toml, not " + ours +
                                                             " of fleet.toml (shard_0.json)");
}

TEST_F(ShardMergeTest, AnotherLotOrShardCountOrAPartialShardIsRefused) {
  const FleetLotFixture smaller({"v00", "v01"});
  std::vector<ShardDocument> shards = Shards(manifest_);
  shards[2] = ShardDocument{"shard_2.json", RegressionDocument(smaller.Expanded(FleetLotFixture::TemplateText()),
                                                               {2, kShards}, RegressionResult{})};
  EXPECT_EQ(MergeShardDocuments(shards).error().message,
            "shard_2.json: fleet.toml expanded to other cases than in shard_0.json (another --data?)");

  shards = Shards(manifest_);
  shards[2].document["shard"]["count"] = 4;
  EXPECT_EQ(MergeShardDocuments(shards).error().message,
            "shard_2.json: shard 2/4, not one of the 3 shards of shard_0.json");

  shards = Shards(manifest_);
  const std::size_t own = shards[0].document["cases"].size();
  ASSERT_GT(own, 0u);
  shards[0].document["cases"].erase(0);
  EXPECT_EQ(MergeShardDocuments(shards).error().message, "shard_0.json: shard 0/3 holds " + std::to_string(own - 1) +
                                                             " of its " + std::to_string(own) +
                                                             " cases (was it run with --case?)");
}

}  // namespace
}  // namespace valvemap::regress

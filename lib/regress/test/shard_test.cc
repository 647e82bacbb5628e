// --shard I/N: every case in exactly one shard for N = 1..7 (the closed-loop and regression acceptance), the hash that
// decides it (FNV-1a 64 reference values; a function of the name alone, so adding cases moves no other case), and bad
// arguments.
#include "regress/shard.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace valvemap::regress {
namespace {

TEST(ShardTest, EveryCaseInExactlyOneShard) {
  std::vector<std::string> names;
  for (int i = 0; i < 40; ++i) names.push_back("valve-" + std::to_string(i));
  for (const char* name : {"fit", "zone", "sysid-static", "sysid-primary-step", "sysid-main-step", "valve-design",
                           "export-golden", "closed-loop"}) {
    names.push_back(name);
  }
  for (int n = 1; n <= 7; ++n) {
    std::map<std::string, int> shards_of;
    for (int i = 0; i < n; ++i) {
      for (const std::string& name : names) shards_of[name] += InShard(name, {i, n}) ? 1 : 0;
    }
    for (const std::string& name : names) EXPECT_EQ(shards_of[name], 1) << name << " with N = " << n;
  }
}

TEST(ShardTest, Fnv1a64ReferenceValues) {
  // From the FNV reference (isthe.com/chongo/tech/comp/fnv): offset basis, "a", "foobar".
  EXPECT_EQ(NameHash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(NameHash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(NameHash("foobar"), 0x85944171f73967e8ull);
}

TEST(ShardTest, ParsesIOverN) {
  Expected<Shard> shard = ParseShard("2/5");
  ASSERT_TRUE(shard.has_value());
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 5);
  for (const char* bad : {"5/5", "-1/3", "1/0", "1", "a/3", "1/3x", "/3", ""}) {
    Expected<Shard> s = ParseShard(bad);
    ASSERT_FALSE(s.has_value()) << bad;
    EXPECT_EQ(s.error().kind, Error::Kind::kUsage);
  }
  EXPECT_EQ(ParseShard("5/5").error().message, "--shard: expected I/N with 0 <= I < N (I 0-based), got \"5/5\"");
}

}  // namespace
}  // namespace valvemap::regress

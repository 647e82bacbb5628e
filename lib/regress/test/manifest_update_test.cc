// --update: the measured values spliced into the manifest text at the expected values' source
// ranges; comments, spacing, order and every other value stay byte for byte.
#include "regress/manifest_update.h"

#include <gtest/gtest.h>

namespace valvemap::regress {
namespace {

constexpr const char* kBefore = R"toml(# regression manifest   (comment kept)
[[case]]
name = "fit"
steps = [["valvemap", "fit", "x.csv"]]   # one step
  [[case.check]]
  figure = "C4"
  document = "m.json"
  pointer = "/c"
  unit = "m"
  expected   =   1.5e-3    # was measured on 2026-12-01, é
  rel = 0.02

  [[case.check]]
  figure = "poles"
  document = "m.json"
  pointer = "/p"
  expected = [[-1, 0],
              [-2.5, 0]]  # two
  poles_rel = 0.1

  [[case.check]]
  figure = "same"
  document = "m.json"
  pointer = "/s"
  unit = "s"
  expected = 0.10000000000000000555   # the same double as 0.1: left alone
  abs = 0
)toml";

constexpr const char* kAfter = R"toml(# regression manifest   (comment kept)
[[case]]
name = "fit"
steps = [["valvemap", "fit", "x.csv"]]   # one step
  [[case.check]]
  figure = "C4"
  document = "m.json"
  pointer = "/c"
  unit = "m"
  expected   =   0.0015300000000000001    # was measured on 2026-12-01, é
  rel = 0.02

  [[case.check]]
  figure = "poles"
  document = "m.json"
  pointer = "/p"
  expected = [[-1.25, 0], [-2.5, 0.5]]  # two
  poles_rel = 0.1

  [[case.check]]
  figure = "same"
  document = "m.json"
  pointer = "/s"
  unit = "s"
  expected = 0.10000000000000000555   # the same double as 0.1: left alone
  abs = 0
)toml";

TEST(ManifestUpdateTest, RewritesOnlyTheValues) {
  Expected<Manifest> manifest = ParseManifest(kBefore, "r.toml");
  ASSERT_TRUE(manifest.has_value()) << manifest.error().message;
  RegressionResult run;
  run.cases = {&manifest->cases[0]};
  CaseResult result;
  result.name = "fit";
  result.steps_ok = true;
  result.outcomes.resize(3);
  result.outcomes[0].measured_available = true;
  result.outcomes[0].measured = 0.0015300000000000001;
  result.outcomes[1].measured_available = true;
  result.outcomes[1].measured_poles = {{-1.25, 0}, {-2.5, 0.5}};
  result.outcomes[2].measured_available = true;
  result.outcomes[2].measured = 0.1;
  run.results = {result};

  const ManifestUpdate update = UpdateExpectations(*manifest, run);
  EXPECT_EQ(update.text, kAfter);
  ASSERT_EQ(update.changes.size(), 2u);
  EXPECT_EQ(update.changes[0], "fit / C4: 0.0015 m -> 0.00153 m (0.0015 -> 0.0015300000000000001)");
  EXPECT_EQ(update.changes[1], "fit / poles: -1, -2.5 rad/s -> -1.25, -2.5+0.5i rad/s");
  EXPECT_TRUE(update.skipped.empty());
  // The updated manifest reads back with the new values.
  Expected<Manifest> again = ParseManifest(update.text, "r.toml");
  ASSERT_TRUE(again.has_value()) << again.error().message;
  EXPECT_EQ(again->cases[0].checks[0].expected, 0.0015300000000000001);
}

TEST(ManifestUpdateTest, FailedStepsAreSkippedNotGuessed) {
  Expected<Manifest> manifest = ParseManifest(kBefore, "r.toml");
  ASSERT_TRUE(manifest.has_value());
  RegressionResult run;
  run.cases = {&manifest->cases[0]};
  CaseResult result;
  result.name = "fit";
  result.message = "case \"fit\": step 1 (valvemap fit) failed with exit code 3";
  run.results = {result};
  const ManifestUpdate update = UpdateExpectations(*manifest, run);
  EXPECT_EQ(update.text, kBefore);
  EXPECT_EQ(update.skipped, std::vector<std::string>{result.message});
}

TEST(ManifestUpdateTest, ByteOffsetCountsUtf8Characters) {
  const std::string text = "ab\n\xc3\xa9x = 1\n";  // line 2: "éx = 1"
  EXPECT_EQ(ByteOffset(text, {1, 1}), 0u);
  EXPECT_EQ(ByteOffset(text, {2, 2}), 5u);  // after the two bytes of é
  EXPECT_EQ(ByteOffset(text, {2, 6}), 9u);
  EXPECT_EQ(ByteOffset(text, {9, 1}), text.size());
}

}  // namespace
}  // namespace valvemap::regress

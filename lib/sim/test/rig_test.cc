#include "sim/rig.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/json_document.h"

namespace valvemap::sim {
namespace {

TEST(Rig, DefaultIsValidAndRoundTripsThroughJson) {
  const Rig rig = DefaultRig();
  ASSERT_TRUE(rig.Validate().has_value());
  const Expected<Rig> back = RigFromJson(RigToJson(rig), "memory");
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(RigToJson(*back), RigToJson(rig));
}

// data/rig/thesis.json is the default rig written out (scripts/make-data): they must agree.
TEST(Rig, BundledThesisRigIsTheDefault) {
  const Expected<Rig> rig = ReadRig(std::string(VALVEMAP_SOURCE_DIR) + "/data/rig/thesis.json");
  ASSERT_TRUE(rig.has_value()) << rig.error().message;
  EXPECT_EQ(RigToJson(*rig), RigToJson(DefaultRig()));
}

TEST(Rig, PartialFileOverridesOnlyWhatItNames) {
  nlohmann::ordered_json document = {{"schema", SchemaName("rig", 1)}, {"main_stage", {{"stiction_N", 0.0}}}};
  const Expected<Rig> rig = RigFromJson(document, "partial.json");
  ASSERT_TRUE(rig.has_value());
  EXPECT_EQ(rig->main_stage.stiction_N, 0.0);
  EXPECT_EQ(rig->main_stage.mass_kg, DefaultRig().main_stage.mass_kg);
}

}  // namespace
}  // namespace valvemap::sim

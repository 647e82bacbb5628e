#include "sim/rig.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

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

// A substep count beyond int is bad input, not a silent wrap-around (4294967297 would become 1).
TEST(Rig, SubstepsBeyondIntAreBadInput) {
  for (const auto& [text, found] : {std::pair{"4294967297", "4294967297"}, std::pair{"-4294967297", "-4294967297"}}) {
    const nlohmann::ordered_json document =
        nlohmann::ordered_json::parse(std::string("{\"integration\": {\"substeps\": ") + text + "}}");
    const Expected<Rig> rig = RigFromJson(document, "r.json");
    ASSERT_FALSE(rig.has_value()) << text;
    EXPECT_EQ(rig.error().message,
              std::string("r.json: integration.substeps must be an integer of at most 2147483647, found ") + found);
  }
  const Expected<Rig> ten =
      RigFromJson(nlohmann::ordered_json::parse("{\"integration\": {\"substeps\": 10}}"), "r.json");
  ASSERT_TRUE(ten.has_value());
  EXPECT_EQ(ten->integration.substeps, 10);
}

}  // namespace
}  // namespace valvemap::sim

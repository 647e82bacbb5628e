// Bad rig files and procedure options: the exact messages (STYLE.md: pinned, in their own file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/json_document.h"
#include "sim/procedures.h"
#include "sim/rig.h"

namespace valvemap::sim {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(RigBadInput, UnknownParameterIsNamed) {
  nlohmann::ordered_json document = {{"schema", SchemaName("rig", 1)}, {"main_stage", {{"mass_lb", 1.0}}}};
  const Expected<Rig> rig = RigFromJson(document, "rig.json");
  ASSERT_FALSE(rig.has_value());
  EXPECT_EQ(rig.error().message, "rig.json: unknown rig parameter \"main_stage.mass_lb\"");
  EXPECT_EQ(rig.error().kind, Error::Kind::kBadInput);
}

TEST(RigBadInput, OutOfRangeParameterIsNamed) {
  nlohmann::ordered_json document = {{"schema", SchemaName("rig", 1)}, {"fluid", {{"bulk_modulus_Pa", -1.0}}}};
  const Expected<Rig> rig = RigFromJson(document, "rig.json");
  ASSERT_FALSE(rig.has_value());
  EXPECT_EQ(rig.error().message, "rig.json: rig: fluid.bulk_modulus_Pa must be positive, got -1.000000");
}

TEST(RigBadInput, SyntaxErrorHasLineAndColumn) {
  const std::string path =
      WriteTemp("valvemap_bad_rig.json", "{\n  \"schema\": \"valvemap/rig/1\",\n  \"fluid\": {,}\n}\n");
  const Expected<Rig> rig = ReadRig(path);
  ASSERT_FALSE(rig.has_value());
  EXPECT_EQ(rig.error().message.rfind(path + ":3:", 0), 0u) << rig.error().message;
  std::filesystem::remove(path);
}

TEST(ProcedureBadArguments, OptionsOutOfRangeAreUsageErrors) {
  StaticFlowOptions static_flow;
  static_flow.step_duration_s = 5.0;
  const auto result = SimulateStaticFlow(SimulationSetup{}, static_flow);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().message, "static-flow: each load step lasts >= 10 s (Sec. 3.2.1)");
  EXPECT_EQ(result.error().kind, Error::Kind::kUsage);

  SinusoidOptions sinusoid;
  sinusoid.amplitude_m = 0.2;
  const auto too_big = SimulateSinusoid(SimulationSetup{}, sinusoid);
  ASSERT_FALSE(too_big.has_value());
  EXPECT_EQ(too_big.error().message, "sinusoid: the amplitude must fit in the stroke of 194.782 mm");
}

}  // namespace
}  // namespace valvemap::sim

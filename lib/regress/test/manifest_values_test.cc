// Named values of a pipeline description ([values]) and a manifest's `values = "FILE"`: each
// {name} in a step is replaced by the value's text when the file is read (a number by the
// shortest text that reads back as it), {data}/{work} stay for the run, and an unknown {name}
// is an error at its file:line:column listing what it could have been. The bundled files take
// the thesis's fixed values (stage/thesis_parameters.h) from data/pipeline.toml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "regress/manifest.h"
#include "stage/thesis_parameters.h"

namespace valvemap::regress {
namespace {

namespace fs = std::filesystem;

constexpr const char* kValues =
    "values.spool_mass_kg = 0.2174\n"
    "values.spring_rate_N_per_m = 3720\n"
    "values.corner_supply_range_Pa = \"3.45e6,6.89e6\"\n";

std::string PipelineError(const std::string& text) {
  Expected<Pipeline> p = ParsePipeline(text, "p.toml");
  return p ? std::string("parsed") : p.error().message;
}

TEST(ManifestValuesTest, ValuesReplaceTheirPlaceholdersAndLeaveDataAndWork) {
  Expected<Pipeline> p = ParsePipeline(
      std::string(kValues) +
          "steps = [[\"sysid\", \"step\", \"{data}/main/*.csv\", \"--fix\", \"m={spool_mass_kg}\", \"--fix\",\n"
          "          \"k={spring_rate_N_per_m}\", \"--supply-range-pa\", \"{corner_supply_range_Pa}\",\n"
          "          \"{spool_mass_kg}/{spring_rate_N_per_m}\", \"-o\", \"{work}/main.json\"]]\n",
      "p.toml");
  ASSERT_TRUE(p.has_value()) << p.error().message;
  EXPECT_EQ(p->steps[0].args,
            (std::vector<std::string>{"sysid", "step", "{data}/main/*.csv", "--fix", "m=0.2174", "--fix", "k=3720",
                                      "--supply-range-pa", "3.45e6,6.89e6", "0.2174/3720", "-o", "{work}/main.json"}));
  EXPECT_EQ(p->values, (NamedValues{{"corner_supply_range_Pa", "3.45e6,6.89e6"},
                                    {"spool_mass_kg", "0.2174"},
                                    {"spring_rate_N_per_m", "3720"}}));
}

// A float is written back as the shortest text with the same double: TOML's 3.45e6 is the word
// "3450000", 1e-7 is "1e-07"; both read back (std::stod) as the value written.
TEST(ManifestValuesTest, AFloatBecomesItsShortestRoundTripText) {
  Expected<Pipeline> p = ParsePipeline(
      "values.a = 3.45e6\nvalues.b = 1e-7\nvalues.c = -0.1\n"
      "steps = [[\"sysid\", \"{a}\", \"{b}\", \"{c}\"]]\n",
      "p.toml");
  ASSERT_TRUE(p.has_value()) << p.error().message;
  EXPECT_EQ(p->steps[0].args, (std::vector<std::string>{"sysid", "3450000", "1e-07", "-0.1"}));
  EXPECT_EQ(std::stod(p->steps[0].args[2]), 1e-7);
}

TEST(ManifestValuesTest, AnUnknownNameIsAnErrorAtItsWord) {
  EXPECT_EQ(PipelineError(std::string(kValues) + "steps = [[\"sysid\", \"step\", \"m={spool_mass}\"]]\n"),
            "p.toml:4:28: unknown placeholder \"{spool_mass}\" (expected {data}, {work}, {corner_supply_range_Pa}, "
            "{spool_mass_kg} or {spring_rate_N_per_m})");
  EXPECT_EQ(PipelineError("steps = [[\"sysid\", \"{m}\"]]\n"),
            "p.toml:1:20: unknown placeholder \"{m}\" (expected {data} or {work})");
  EXPECT_EQ(PipelineError("values.m = 1\nsteps = [[\"sysid\", \"x={m\"]]\n"),
            "p.toml:2:20: unknown placeholder \"{m\" (expected {data}, {work} or {m})");
}

TEST(ManifestValuesTest, BadValues) {
  EXPECT_EQ(PipelineError("values = 3\nsteps = [[\"sysid\"]]\n"),
            "p.toml:1:10: expected a [values] table of name = number or \"text\"");
  EXPECT_EQ(PipelineError("values.data = 3\nsteps = [[\"sysid\"]]\n"),
            "p.toml:1:8: expected a value name of letters, digits and '_' other than data, work, name and path, "
            "got \"data\"");
  EXPECT_EQ(PipelineError("values.m = [1, 2]\nsteps = [[\"sysid\"]]\n"),
            "p.toml:1:12: expected a finite number or a string for value \"m\"");
  EXPECT_EQ(PipelineError("values.m = nan\nsteps = [[\"sysid\"]]\n"),
            "p.toml:1:12: expected a finite number or a string for value \"m\"");
}

// A manifest's `values` names a pipeline description (relative to the manifest); its values
// serve the cases' and the templates' steps, and an unknown name lists them.
TEST(ManifestValuesTest, AManifestTakesTheValuesOfADescription) {
  const fs::path dir = fs::temp_directory_path() / ("manifest_values_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << kValues << "steps = [[\"sysid\", \"design\", \"plant.json\"]]\n";
  const std::string check =
      "  [[case.check]]\n  figure = \"f\"\n  document = \"d.json\"\n  pointer = \"/x\"\n"
      "  unit = \"1\"\n  expected = 1\n  rel = 0.1\n";
  Expected<Manifest> m = ParseManifest(
      "values = \"p.toml\"\n[[case]]\nname = \"c\"\n"
      "steps = [[\"sysid\", \"step\", \"--fix\", \"k={spring_rate_N_per_m}\"]]\n" +
          check,
      (dir / "r.toml").string());
  ASSERT_TRUE(m.has_value()) << m.error().message;
  EXPECT_EQ(m->cases[0].steps[0].args, (std::vector<std::string>{"sysid", "step", "--fix", "k=3720"}));
  m = ParseManifest(
      "values = \"p.toml\"\n[[template]]\nfor_each = \"{data}/v/*/\"\n"
      "steps = [[\"sysid\", \"{path}s.csv\", \"m={spool_mass_kg}\", \"{nam}\"]]\n"
      "  [[template.check]]\n  figure = \"f\"\n  document = \"d.json\"\n  pointer = \"/x\"\n"
      "  unit = \"1\"\n  min = 0\n",
      (dir / "r.toml").string());
  ASSERT_FALSE(m.has_value());
  EXPECT_EQ(m.error().message, (dir / "r.toml").string() +
                                   ":4:56: unknown placeholder \"{nam}\" (expected {data}, {work}, {name}, {path}, "
                                   "{corner_supply_range_Pa}, {spool_mass_kg} or {spring_rate_N_per_m})");
  m = ParseManifest("values = 1\n[[case]]\nname = \"c\"\nsteps = [[\"sysid\"]]\n" + check, (dir / "r.toml").string());
  ASSERT_FALSE(m.has_value());
  EXPECT_EQ(m.error().message,
            (dir / "r.toml").string() +
                ":1:10: expected values = \"FILE\" (a pipeline description, relative to the manifest)");
  fs::remove_all(dir);
}

// The bundled description holds the thesis's m, k (eq 2.34) and the corner supplies, and the
// bundled pipeline, manifest and fleet acceptance hold them through it: the main-stage step of
// each fixes exactly the thesis's numbers.
TEST(ManifestValuesTest, TheBundledFilesTakeTheThesissValuesFromThePipeline) {
  const std::string data = std::string(VALVEMAP_SOURCE_DIR) + "/data/";
  Expected<Pipeline> p = ReadPipeline(data + "pipeline.toml");
  ASSERT_TRUE(p.has_value()) << p.error().message;
  EXPECT_EQ(std::stod(p->values.at("spool_mass_kg")), thesis::kSpoolMass_kg);
  EXPECT_EQ(std::stod(p->values.at("spring_rate_N_per_m")), thesis::kSpringRate_N_per_m);
  const std::string range = p->values.at("corner_supply_range_Pa");
  const std::size_t comma = range.find(',');
  ASSERT_NE(comma, std::string::npos) << range;
  EXPECT_EQ(std::stod(range.substr(0, comma)), thesis::kSpoolTestSupplyRange_Pa[0]);
  EXPECT_EQ(std::stod(range.substr(comma + 1)), thesis::kSpoolTestSupplyRange_Pa[1]);
  const auto has = [](const std::vector<Step>& steps, const std::string& word) {
    for (const Step& step : steps) {
      if (std::find(step.args.begin(), step.args.end(), word) != step.args.end()) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(p->steps, "m=0.2174"));
  EXPECT_TRUE(has(p->steps, "k=3720"));
  EXPECT_TRUE(has(p->steps, "3.45e6,6.89e6"));
  Expected<Manifest> regress = ReadManifest(data + "regress.toml");
  ASSERT_TRUE(regress.has_value()) << regress.error().message;
  const auto main_step = std::find_if(regress->cases.begin(), regress->cases.end(),
                                      [](const Case& c) { return c.name == "sysid-main-step"; });
  ASSERT_NE(main_step, regress->cases.end());
  EXPECT_TRUE(has(main_step->steps, "m=0.2174"));
  EXPECT_TRUE(has(main_step->steps, "k=3720"));
  Expected<Manifest> fleet = ReadManifest(data + "fleet.toml");
  ASSERT_TRUE(fleet.has_value()) << fleet.error().message;
  EXPECT_TRUE(has(fleet->templates[0].pattern.steps, "m=0.2174"));
}

}  // namespace
}  // namespace valvemap::regress

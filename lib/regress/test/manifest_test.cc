// The manifest reader on a valid manifest: cases, steps, "> FILE", placeholders kept for the
// runner, each tolerance kind with its defaults, and the source ranges --update splices at.
#include "regress/manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace valvemap::regress {
namespace {

constexpr const char* kManifest = R"toml(# comment
[[case]]
name = "fit"
steps = [
  ["valvemap", "fit", "{data}/sim-static/*.csv", "-o", "{work}/model.json"],
  ["valvesim", "lffc", "--json", ">", "lffc.json"],
]
  [[case.check]]
  figure = "C4"
  document = "model.json"
  pointer = "/coefficients/C4"
  unit = "m^2/(s Pa^0.5)"
  expected = 9.5e-05   # drift
  sigma = "/stderr/C4"

  [[case.check]]
  figure = "poles"
  document = "main.json"
  pointer = "/poles_rad_s"
  expected = [[-0.2, 0], [-83000, 0]]
  poles_rel = 0.03

  [[case.check]]
  figure = "zone"
  document = "zone.json"
  pointer = "/"
  expected = "regress/zone.json"
  iou_min = 0.9

  [[case.check]]
  figure = "digest"
  document = "valve_params.h"
  expected = "ab"
  sha256_from = "#ifndef"

[[case]]
name = "b"
steps = [["sysid", "static", "x.csv"]]
  [[case.check]]
  figure = "fit"
  document = "d.json"
  pointer = "/fit_pct"
  unit = "%"
  expected = 96
  min = 90
)toml";

TEST(ManifestTest, ReadsCasesStepsAndChecks) {
  Expected<Manifest> m = ParseManifest(kManifest, "/tmp/x/regress.toml");
  ASSERT_TRUE(m.has_value()) << m.error().message;
  EXPECT_EQ(m->directory, "/tmp/x");
  ASSERT_EQ(m->cases.size(), 2u);
  const Case& fit = m->cases[0];
  EXPECT_EQ(fit.name, "fit");
  ASSERT_EQ(fit.steps.size(), 2u);
  EXPECT_EQ(fit.steps[0].args,
            (std::vector<std::string>{"valvemap", "fit", "{data}/sim-static/*.csv", "-o", "{work}/model.json"}));
  EXPECT_EQ(fit.steps[0].stdout_file, "");
  EXPECT_EQ(fit.steps[1].args, (std::vector<std::string>{"valvesim", "lffc", "--json"}));
  EXPECT_EQ(fit.steps[1].stdout_file, "lffc.json");
  ASSERT_EQ(fit.checks.size(), 4u);

  const Check& c4 = fit.checks[0];
  EXPECT_EQ(c4.kind, ToleranceKind::kSigma);
  EXPECT_EQ(c4.sigma_pointer, "/stderr/C4");
  EXPECT_EQ(c4.tolerance, 3.0);  // k defaults to 3 standard errors
  EXPECT_EQ(c4.expected, 9.5e-05);
  // "  expected = 9.5e-05" on line 13: the value spans columns 14..20.
  EXPECT_EQ(c4.expected_range.begin.line, 13);
  EXPECT_EQ(c4.expected_range.begin.column, 14);
  EXPECT_EQ(c4.expected_range.end.column, 21);
  EXPECT_EQ(c4.position.line, 9);  // the check's first key, "figure"

  const Check& poles = fit.checks[1];
  EXPECT_EQ(poles.kind, ToleranceKind::kPoles);
  EXPECT_EQ(poles.unit, "rad/s");
  ASSERT_EQ(poles.expected_poles.size(), 2u);
  EXPECT_EQ(poles.expected_poles[1], std::complex<double>(-83000, 0));
  EXPECT_EQ(poles.tolerance, 0.03);

  EXPECT_EQ(fit.checks[2].kind, ToleranceKind::kZoneIou);
  EXPECT_EQ(fit.checks[2].expected_text, "regress/zone.json");
  EXPECT_EQ(fit.checks[3].kind, ToleranceKind::kSha256);
  EXPECT_EQ(fit.checks[3].digest_from, "#ifndef");
  EXPECT_EQ(fit.checks[3].pointer, "");

  const Check& bound = m->cases[1].checks[0];
  EXPECT_EQ(bound.kind, ToleranceKind::kMin);
  EXPECT_EQ(bound.tolerance, 90.0);
  EXPECT_EQ(bound.expected, 96.0);  // an integer reads as a number too
}

TEST(ManifestTest, ToleranceKindsRoundTripAsStrings) {
  for (const ToleranceKind kind :
       {ToleranceKind::kSigma, ToleranceKind::kRelative, ToleranceKind::kAbsolute, ToleranceKind::kMax,
        ToleranceKind::kMin, ToleranceKind::kPoles, ToleranceKind::kZoneIou, ToleranceKind::kSha256}) {
    Expected<ToleranceKind> back = ToleranceKindFromString(ToString(kind));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, kind);
  }
  EXPECT_FALSE(ToleranceKindFromString("relative").has_value());
}

// A case's `pipeline` key: the description's steps (relative to the manifest) run first, then
// the case's own; a malformed description is reported at its own place.
TEST(ManifestTest, APipelineKeyPutsTheDescriptionsStepsFirst) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("manifest_pipeline_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "p.toml") << "description = \"two steps\"\n"
                                   "steps = [[\"valvemap\", \"fit\", \"{data}/a.csv\", \"-o\", \"model.json\"],\n"
                                   "         [\"sysid\", \"design\", \"plant.json\"]]\n";
  std::ofstream(dir / "bad.toml") << "steps = [[\"valvemap\", \"fit\"]]\nname = \"x\"\n";
  const std::string head = "[[case]]\nname = \"c\"\npipeline = \"";
  const std::string check =
      "  [[case.check]]\n  figure = \"f\"\n  document = \"d.json\"\n  pointer = \"/x\"\n"
      "  unit = \"1\"\n  expected = 1\n  rel = 0.1\n";
  Expected<Manifest> m =
      ParseManifest(head + "p.toml\"\nsteps = [[\"valvesim\", \"lffc\"]]\n" + check, (dir / "r.toml").string());
  ASSERT_TRUE(m.has_value()) << m.error().message;
  ASSERT_EQ(m->cases[0].steps.size(), 3u);
  EXPECT_EQ(m->cases[0].steps[0].args,
            (std::vector<std::string>{"valvemap", "fit", "{data}/a.csv", "-o", "model.json"}));
  EXPECT_EQ(m->cases[0].steps[1].args, (std::vector<std::string>{"sysid", "design", "plant.json"}));
  EXPECT_EQ(m->cases[0].steps[2].args, (std::vector<std::string>{"valvesim", "lffc"}));
  // Without steps of its own the case runs the pipeline alone.
  m = ParseManifest(head + "p.toml\"\n" + check, (dir / "r.toml").string());
  ASSERT_TRUE(m.has_value()) << m.error().message;
  EXPECT_EQ(m->cases[0].steps.size(), 2u);
  m = ParseManifest(head + "bad.toml\"\n" + check, (dir / "r.toml").string());
  ASSERT_FALSE(m.has_value());
  EXPECT_EQ(m.error().message, (dir / "bad.toml").string() +
                                   ":2:1: unknown key \"name\" in a pipeline description (expected one of: "
                                   "description, timeout_s, values, steps)");
  m = ParseManifest(head + "missing.toml\"\n" + check, (dir / "r.toml").string());
  ASSERT_FALSE(m.has_value());
  EXPECT_EQ(m.error().message, "cannot open " + (dir / "missing.toml").string() + ": No such file or directory");
  fs::remove_all(dir);
}

TEST(ManifestTest, BundledPipelineParses) {
  Expected<Pipeline> p = ReadPipeline(std::string(VALVEMAP_SOURCE_DIR) + "/data/pipeline.toml");
  ASSERT_TRUE(p.has_value()) << p.error().message;
  EXPECT_EQ(p->steps.front().args[1], "fit");
  EXPECT_EQ(p->steps.back().args[1], "export");
}

TEST(ManifestTest, BundledManifestParses) {
  Expected<Manifest> m = ReadManifest(std::string(VALVEMAP_SOURCE_DIR) + "/data/regress.toml");
  ASSERT_TRUE(m.has_value()) << m.error().message;
  EXPECT_GE(m->cases.size(), 7u);
}

}  // namespace
}  // namespace valvemap::regress

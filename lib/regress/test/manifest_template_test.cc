// [[template]]: one case per glob match in sorted order whatever the folders' creation order,
// {name}/{path} substituted, acceptance limits as checks, the --list text, and the exact
// messages of a template that matches nothing, names a case twice or has a stored expectation.
#include <gtest/gtest.h>

#include <fstream>

#include "fleet_lot_fixture.h"
#include "regress/regress_report.h"

namespace valvemap::regress {
namespace {

using testing::FleetLotFixture;

std::string ParseError(const std::string& text) {
  Expected<Manifest> manifest = ParseManifest(text, "t.toml");
  return manifest ? std::string("parsed") : manifest.error().message;
}

TEST(ManifestTemplateTest, MatchesBecomeCasesInSortedOrderAfterTheOwnCases) {
  const FleetLotFixture lot({"SN-0003", "SN-0001", "SN-0002"});
  std::ofstream(lot.directory() + "/valves/notes.txt") << "not a folder\n";  // "*/" skips files
  const std::string text =
      "[[case]]\nname = \"own\"\nsteps = [[\"sysid\", \"static\"]]\n"
      "  [[case.check]]\n  figure = \"f\"\n  document = \"d.json\"\n  pointer = \"/f\"\n"
      "  unit = \"1\"\n  expected = 1\n  rel = 0.1\n" +
      FleetLotFixture::TemplateText(1.0, 2.0);
  const Manifest manifest = lot.Expanded(text);
  ASSERT_EQ(manifest.cases.size(), 4u);
  EXPECT_EQ(manifest.cases[0].name, "own");
  EXPECT_EQ(manifest.cases[1].name, "SN-0001");
  EXPECT_EQ(manifest.cases[2].name, "SN-0002");
  EXPECT_EQ(manifest.cases[3].name, "SN-0003");
  const Case& c = manifest.cases[2];
  EXPECT_EQ(c.description, "valve SN-0002");
  EXPECT_EQ(c.steps[0].args,
            (std::vector<std::string>{"valvemap", "fit", lot.directory() + "/valves/SN-0002/static-flow_*.csv", "-o",
                                      "SN-0002.json"}));
  ASSERT_EQ(c.checks.size(), 1u);
  EXPECT_EQ(c.checks[0].kind, ToleranceKind::kLimits);
  EXPECT_EQ(c.checks[0].document, "SN-0002.json");
  EXPECT_EQ(c.checks[0].minimum, 1.0);
  EXPECT_EQ(c.checks[0].maximum, 2.0);
}

TEST(ManifestTemplateTest, ListPrintsTheExpandedCases) {
  const FleetLotFixture lot({"SN-0002", "SN-0001"});
  const Manifest manifest = lot.Expanded(FleetLotFixture::TemplateText(0.5, 1.5));
  RegressionOptions options;
  options.cases = {"SN-0002"};
  const std::string d = lot.directory();
  EXPECT_EQ(CaseList(SelectCases(manifest, RegressionOptions{})),
            "SN-0001\n"
            "  valvemap fit " +
                d +
                "/valves/SN-0001/static-flow_*.csv -o SN-0001.json\n"
                "  check x: /x in SN-0001.json, 0.5 m .. 1.5 m\n"
                "SN-0002\n"
                "  valvemap fit " +
                d +
                "/valves/SN-0002/static-flow_*.csv -o SN-0002.json\n"
                "  check x: /x in SN-0002.json, 0.5 m .. 1.5 m\n");
  EXPECT_EQ(CaseList(SelectCases(manifest, options)),
            "SN-0002\n"
            "  valvemap fit " +
                d +
                "/valves/SN-0002/static-flow_*.csv -o SN-0002.json\n"
                "  check x: /x in SN-0002.json, 0.5 m .. 1.5 m\n");
}

TEST(ManifestTemplateTest, FilesAreNamedWithoutTheirExtension) {
  const FleetLotFixture lot({});
  std::filesystem::create_directories(lot.directory() + "/runs");
  for (const char* name : {"b.csv", "a.csv"}) std::ofstream(lot.directory() + "/runs/" + name) << "t\n";
  std::string text = FleetLotFixture::TemplateText();
  text.replace(text.find("{data}/valves/*/"), 16, "{data}/runs/*.csv");
  const Manifest manifest = lot.Expanded(text);
  ASSERT_EQ(manifest.cases.size(), 2u);
  EXPECT_EQ(manifest.cases[0].name, "a");
  EXPECT_EQ(manifest.cases[1].steps[0].args[2], lot.directory() + "/runs/b.csvstatic-flow_*.csv");
}

TEST(ManifestTemplateTest, ExpansionErrorsNameTheTemplate) {
  const FleetLotFixture empty({});
  Expected<Manifest> manifest = ParseManifest(FleetLotFixture::TemplateText(), "t.toml");
  ASSERT_TRUE(manifest.has_value());
  Expected<void> none = ExpandTemplates(*manifest, empty.directory());
  ASSERT_FALSE(none.has_value());
  EXPECT_EQ(none.error().message, "t.toml:1:1: for_each \"{data}/valves/*/\" matches nothing in " + empty.directory());
  EXPECT_EQ(none.error().kind, Error::Kind::kBadInput);

  const FleetLotFixture lot({"a", "b"});
  std::string fixed = FleetLotFixture::TemplateText();
  fixed.replace(fixed.find("description"), 0, "name = \"same\"\n");
  Expected<Manifest> twice = ParseManifest(fixed, "t.toml");
  ASSERT_TRUE(twice.has_value());
  Expected<void> duplicate = ExpandTemplates(*twice, lot.directory());
  ASSERT_FALSE(duplicate.has_value());
  EXPECT_EQ(duplicate.error().message,
            "t.toml:1:1: template for \"" + lot.directory() + "/valves/b/\": case \"same\" appears twice");
}

TEST(ManifestTemplateTest, TemplateChecksAreAcceptanceLimits) {
  const std::string head =
      "[[template]]\nfor_each = \"{data}/*/\"\nsteps = [[\"sysid\", \"{path}\"]]\n"
      "[[template.check]]\nfigure = \"k\"\ndocument = \"m.json\"\npointer = \"/k\"\nunit = \"N/m\"\n";
  EXPECT_EQ(ParseError(head + "max = 2\nexpected = 1\n"),
            "t.toml:10:1: unknown key \"expected\" in a template check (expected one of: figure, document, "
            "pointer, unit, min, max)");
  EXPECT_EQ(ParseError(head), "t.toml:5:1: expected min and/or max (acceptance limits) in check \"k\"");
  EXPECT_EQ(ParseError(head + "min = 3\nmax = 2\n"), "t.toml:10:7: expected max >= min in check \"k\"");
  EXPECT_EQ(ParseError("[[template]]\nfor_each = \"{data}/*/\"\nsteps = [[\"sysid\", \"{nam}\"]]\n"),
            "t.toml:3:20: unknown placeholder \"{nam}\" (expected {data}, {work}, {name} or {path})");
  EXPECT_EQ(ParseError("[[template]]\nsteps = [[\"sysid\"]]\n[[template.check]]\nfigure = \"k\"\ndocument = \"m\"\n"
                       "pointer = \"/k\"\nunit = \"1\"\nmin = 1\n"),
            "t.toml:1:1: expected for_each = \"...\" in template \"{name}\"");
  // {name} and {path} belong to templates only.
  EXPECT_EQ(ParseError("[[case]]\nname = \"c\"\nsteps = [[\"sysid\", \"{path}\"]]\n"),
            "t.toml:3:20: unknown placeholder \"{path}\" (expected {data} or {work})");
}

TEST(ManifestTemplateTest, LimitsPassInsideAndNameTheLimitOutside) {
  Check check;
  check.figure = "spring rate";
  check.document = "main.json";
  check.pointer = "/k_N_per_m";
  check.unit = "N/m";
  check.kind = ToleranceKind::kLimits;
  check.minimum = 3600.0;
  check.maximum = 4550.0;
  const CheckOutcome inside = EvaluateCheck(check, R"({"k_N_per_m": 4000})", nullptr);
  EXPECT_TRUE(inside.pass);
  EXPECT_EQ(inside.measured, 4000.0);
  const CheckOutcome above = EvaluateCheck(check, R"({"k_N_per_m": 5084.15})", nullptr);
  EXPECT_FALSE(above.pass);
  EXPECT_EQ(above.message, "figure \"spring rate\": above the acceptance limit 4550 N/m");
  const CheckOutcome below = EvaluateCheck(check, R"({"k_N_per_m": 3599.5})", nullptr);
  EXPECT_EQ(below.message, "figure \"spring rate\": below the acceptance limit 3600 N/m");
  EXPECT_EQ(FormatTolerance(check, above), "3600 N/m .. 4550 N/m");
  check.maximum.reset();
  EXPECT_TRUE(EvaluateCheck(check, R"({"k_N_per_m": 5084.15})", nullptr).pass);
  EXPECT_EQ(FormatTolerance(check, above), ">= 3600 N/m");
}

}  // namespace
}  // namespace valvemap::regress

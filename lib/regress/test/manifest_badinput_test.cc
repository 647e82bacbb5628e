// Bad manifests (OpenCV *_badarg style): each error's exact text, with file:line:column.
#include <gtest/gtest.h>

#include <string>

#include "regress/manifest.h"

namespace valvemap::regress {
namespace {

constexpr const char* kCaseHead = "[[case]]\nname = \"c\"\nsteps = [[\"valvemap\", \"fit\", \"a.csv\"]]\n";
constexpr const char* kCheck =
    "[[case.check]]\nfigure = \"C4\"\ndocument = \"m.json\"\npointer = \"/c\"\nunit = \"m\"\nexpected = 1\n";

std::string ErrorOf(const std::string& text) {
  Expected<Manifest> m = ParseManifest(text, "r.toml");
  return m.has_value() ? std::string("(parsed)") : m.error().message;
}

TEST(ManifestBadInputTest, InvalidToml) {
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"c\nsteps = 1\n"),
            "r.toml:2:10: expected valid TOML: Error while parsing string: unescaped control characters other "
            "than TAB (U+0009) are explicitly prohibited");
}

TEST(ManifestBadInputTest, NoCase) {
  EXPECT_EQ(ErrorOf("# nothing\n"), "r.toml:1:1: expected at least one [[case]] or [[template]]");
  EXPECT_EQ(ErrorOf("title = \"x\"\n"),
            "r.toml:1:1: unknown key \"title\" (expected values = \"FILE\", [[case]] or [[template]] tables)");
}

TEST(ManifestBadInputTest, UnknownKeysAreNamedWithTheKnownOnes) {
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + "timeout = 3\n" + kCheck + "rel = 0.1\n"),
            "r.toml:4:1: unknown key \"timeout\" in a case (expected one of: name, description, timeout_s, pipeline, "
            "steps, check)");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = 0.1\nexpectd = 2\n"),
            "r.toml:11:1: unknown key \"expectd\" in a check (expected one of: figure, document, pointer, unit, "
            "expected, k, sigma, rel, abs, max, min, poles_rel, iou_min, sha256_from)");
}

TEST(ManifestBadInputTest, TimeoutMustBePositiveSeconds) {
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + "timeout_s = 0\n" + kCheck + "rel = 0.1\n"),
            "r.toml:4:13: expected timeout_s > 0 (seconds) in case \"c\"");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + "timeout_s = \"1 min\"\n" + kCheck + "rel = 0.1\n"),
            "r.toml:4:13: expected a number for timeout_s");
}

TEST(ManifestBadInputTest, Steps) {
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"c\"\nsteps = [[\"rm\", \"-rf\"]]\n" + std::string(kCheck) + "rel = 0.1\n"),
            "r.toml:3:11: expected a tool (valvemap, sysid or valvesim), got \"rm\"");
  EXPECT_EQ(
      ErrorOf("[[case]]\nname = \"c\"\nsteps = [[\"sysid\", \"{dat}/x\"]]\n" + std::string(kCheck) + "rel = 0.1\n"),
      "r.toml:3:20: unknown placeholder \"{dat}\" (expected {data} or {work})");
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"c\"\nsteps = [[\"sysid\", \">\", \"a\", \"b\"]]\n" + std::string(kCheck) +
                    "rel = 0.1\n"),
            "r.toml:3:20: expected \">\" to be followed by one file name, last in the step");
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"c\"\nsteps = []\n" + std::string(kCheck) + "rel = 0.1\n"),
            "r.toml:3:9: expected steps = [[\"tool\", ...], ...] in case \"c\"");
  EXPECT_EQ(ErrorOf("[[case]]\nname = \"a b\"\nsteps = [[\"sysid\"]]\n" + std::string(kCheck) + "rel = 0.1\n"),
            "r.toml:2:8: expected a case name of letters, digits, '-', '_' and '.' (it names the work "
            "directory), got \"a b\"");
}

TEST(ManifestBadInputTest, Tolerances) {
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck),
            "r.toml:5:1: expected exactly one tolerance key (sigma, rel, abs, max, min, poles_rel, iou_min, "
            "sha256_from) in check \"C4\", found none");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = 0.1\nabs = 2\n"),
            "r.toml:11:7: expected exactly one tolerance key (sigma, rel, abs, max, min, poles_rel, iou_min, "
            "sha256_from) in check \"C4\", found 2");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = -0.1\n"),
            "r.toml:10:7: expected a finite non-negative number for rel");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = 0.1\nk = 2\n"),
            "r.toml:11:5: k belongs to a sigma check; check \"C4\" has rel");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "sigma = \"stderr/C4\"\n"),
            "r.toml:10:9: expected a JSON pointer starting with '/', got \"stderr/C4\"");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) +
                    "[[case.check]]\nfigure = \"p\"\ndocument = \"m.json\"\npointer = \"/p\"\nexpected = [1, 2]\n"
                    "poles_rel = 0.1\n"),
            "r.toml:8:13: expected a pole as [re, im] (rad/s)");
}

TEST(ManifestBadInputTest, RequiredFieldsAndDuplicates) {
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + "[[case.check]]\nfigure = \"C4\"\npointer = \"/c\"\nrel = 1\n"),
            "r.toml:5:1: expected document = \"...\" in check \"C4\"");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = 0.1\n" + kCheck + "rel = 0.1\n"),
            "r.toml:12:1: figure \"C4\" appears twice in case \"c\"");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + kCheck + "rel = 0.1\n" + kCaseHead + kCheck + "rel = 0.1\n"),
            "r.toml:11:1: case \"c\" appears twice");
  EXPECT_EQ(ErrorOf(std::string(kCaseHead) + "[[case.check]]\nfigure = \"C4\"\ndocument = \"m.json\"\n"
                                             "pointer = \"/c\"\nexpected = 1\nrel = 0.1\n"),
            "r.toml:5:1: expected unit = \"...\" in check \"C4\"");
}

TEST(ManifestBadInputTest, UnreadableFile) {
  Expected<Manifest> m = ReadManifest("/nonexistent/regress.toml");
  ASSERT_FALSE(m.has_value());
  EXPECT_EQ(m.error().message, "cannot open /nonexistent/regress.toml: No such file or directory");
  EXPECT_EQ(m.error().kind, Error::Kind::kBadInput);
}

}  // namespace
}  // namespace valvemap::regress

// Each tolerance kind passing and failing on known numbers, and the zone IoU on shapes whose
// overlap is known analytically.
#include "regress/check.h"

#include <gtest/gtest.h>

#include "base/sha256.h"
#include "regress/zone_overlap.h"

namespace valvemap::regress {
namespace {

// g++ 12 warns falsely on these string assignments once inlined (-Wrestrict, GCC bug 105329).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
Check Scalar(ToleranceKind kind, double expected, double tolerance) {
  Check check;
  check.figure = "C4";
  check.document = "m.json";
  check.pointer = "/c/C4";
  check.unit = "m";
  check.kind = kind;
  check.expected = expected;
  check.tolerance = tolerance;
  check.sigma_pointer = "/se/C4";
  return check;
}
#pragma GCC diagnostic pop

constexpr const char* kDocument = R"json({"c": {"C4": 10.5}, "se": {"C4": 0.25}, "name": "x",
  "poles": [[-200, 0], [-0.2, 0], [-5, 3], [-5, -3]]})json";

TEST(CheckTest, SigmaDrift) {
  // 10.5 is 2 standard errors (0.25) from 10: inside k = 3, outside k = 1.5.
  const CheckOutcome pass = EvaluateCheck(Scalar(ToleranceKind::kSigma, 10.0, 3.0), kDocument, nullptr);
  EXPECT_TRUE(pass.pass) << pass.message;
  EXPECT_EQ(pass.measured, 10.5);
  EXPECT_EQ(pass.sigma, 0.25);
  const CheckOutcome fail = EvaluateCheck(Scalar(ToleranceKind::kSigma, 10.0, 1.5), kDocument, nullptr);
  EXPECT_FALSE(fail.pass);
  EXPECT_EQ(fail.message, "figure \"C4\": drifted 2 standard errors (allowed 1.5)");
}

TEST(CheckTest, RelativeAndAbsolute) {
  // 10.5 vs 10: 5 % and 0.5 m off.
  EXPECT_TRUE(EvaluateCheck(Scalar(ToleranceKind::kRelative, 10.0, 0.05), kDocument, nullptr).pass);
  const CheckOutcome rel = EvaluateCheck(Scalar(ToleranceKind::kRelative, 10.0, 0.04), kDocument, nullptr);
  EXPECT_FALSE(rel.pass);
  EXPECT_EQ(rel.message, "figure \"C4\": off by 5 % (allowed 4 %)");
  EXPECT_TRUE(EvaluateCheck(Scalar(ToleranceKind::kAbsolute, 10.0, 0.5), kDocument, nullptr).pass);
  const CheckOutcome abs = EvaluateCheck(Scalar(ToleranceKind::kAbsolute, 10.0, 0.4), kDocument, nullptr);
  EXPECT_FALSE(abs.pass);
  EXPECT_EQ(abs.message, "figure \"C4\": off by 0.5 m");
}

TEST(CheckTest, Bounds) {
  EXPECT_TRUE(EvaluateCheck(Scalar(ToleranceKind::kMax, 10.0, 10.5), kDocument, nullptr).pass);
  const CheckOutcome max = EvaluateCheck(Scalar(ToleranceKind::kMax, 10.0, 10.4), kDocument, nullptr);
  EXPECT_FALSE(max.pass);
  EXPECT_EQ(max.message, "figure \"C4\": above the bound 10.4 m");
  EXPECT_TRUE(EvaluateCheck(Scalar(ToleranceKind::kMin, 10.0, 10.5), kDocument, nullptr).pass);
  const CheckOutcome min = EvaluateCheck(Scalar(ToleranceKind::kMin, 10.0, 10.6), kDocument, nullptr);
  EXPECT_FALSE(min.pass);
  EXPECT_EQ(min.message, "figure \"C4\": below the bound 10.6 m");
}

TEST(CheckTest, MissingOrNonNumericFiguresFailWithTheReason) {
  Check check = Scalar(ToleranceKind::kRelative, 10.0, 0.1);
  check.pointer = "/c/C5";
  EXPECT_EQ(EvaluateCheck(check, kDocument, nullptr).message, "figure \"C4\": /c/C5 not found in m.json");
  check.pointer = "/name";
  EXPECT_EQ(EvaluateCheck(check, kDocument, nullptr).message, "figure \"C4\": /name in m.json is not a number (\"x\")");
  EXPECT_EQ(EvaluateCheck(check, "{not json", nullptr).message, "figure \"C4\": m.json is not a JSON document");
  EXPECT_FALSE(EvaluateCheck(check, "{not json", nullptr).measured_available);
}

TEST(CheckTest, PointerSelectsArrayElementsByName) {
  const nlohmann::json document = nlohmann::json::parse(
      R"json({"cases": [{"name": "a", "pct": 1.5}, {"name": "b", "pct": 2.5}], "x": {"a/b": 4}})json");
  const auto b = ResolvePointer(document, "/cases/[name=b]/pct", "lffc.json");
  ASSERT_TRUE(b.has_value()) << b.error();
  EXPECT_EQ(**b, 2.5);
  EXPECT_EQ(**ResolvePointer(document, "/cases/0/pct", "lffc.json"), 1.5);
  EXPECT_EQ(**ResolvePointer(document, "/x/a~1b", "lffc.json"), 4);  // RFC 6901 escapes
  EXPECT_EQ(*ResolvePointer(document, "/", "lffc.json"), &document);
  EXPECT_EQ(ResolvePointer(document, "/cases/[name=c]/pct", "lffc.json").error(),
            "no element [name=c] in /cases of lffc.json");
  EXPECT_EQ(ResolvePointer(document, "/x/[name=a]", "lffc.json").error(),
            "/x in lffc.json is not an array (for [name=a])");
  EXPECT_EQ(ResolvePointer(document, "/cases/2/pct", "lffc.json").error(), "/cases/2/pct not found in lffc.json");
}

TEST(CheckTest, PolesMatchedByMagnitude) {
  Check check = Scalar(ToleranceKind::kPoles, 0.0, 0.02);
  check.pointer = "/poles";
  // Given in another order; -5 +- 3i off by |(-5+3i) - (-5+3.1i)| = 0.1 = 1.69981 % of |-5+3.1i|.
  check.expected_poles = {{-0.2, 0}, {-5, 3.1}, {-5, -3.1}, {-200, 0}};
  const CheckOutcome pass = EvaluateCheck(check, kDocument, nullptr);
  EXPECT_TRUE(pass.pass) << pass.message;
  EXPECT_NEAR(pass.measured, 0.1 / std::abs(std::complex<double>(-5, 3.1)), 1e-15);
  check.tolerance = 0.01;
  const CheckOutcome fail = EvaluateCheck(check, kDocument, nullptr);
  EXPECT_FALSE(fail.pass);
  EXPECT_EQ(fail.message,
            "figure \"C4\": pole -5+3i rad/s is 1.69981 % from the expected -5+3.1i rad/s (tolerance 1 %)");
  check.expected_poles.pop_back();
  EXPECT_EQ(EvaluateCheck(check, kDocument, nullptr).message,
            "figure \"C4\": 4 poles measured (-0.2, -5+3i, -5-3i, -200 rad/s), 3 expected");
}

TEST(CheckTest, DigestFromAMarkerLine) {
  Check check;
  check.figure = "header";
  check.document = "h.h";
  check.kind = ToleranceKind::kSha256;
  check.digest_from = "#ifndef";
  const std::string body = "#ifndef X\nint x;\n#endif\n";
  check.expected_text = Sha256Hex(body);
  // Banners that differ (paths, dates) do not change the digest; the body does.
  EXPECT_TRUE(EvaluateCheck(check, "/* made in /home/a on Monday */\n" + body, nullptr).pass);
  EXPECT_TRUE(EvaluateCheck(check, "/* made in /ci/b on Tuesday */\n" + body, nullptr).pass);
  const CheckOutcome changed = EvaluateCheck(check, "/* */\n#ifndef X\nint y;\n#endif\n", nullptr);
  EXPECT_FALSE(changed.pass);
  EXPECT_EQ(changed.message,
            "figure \"header\": h.h changed (SHA-256 " + Sha256Hex("#ifndef X\nint y;\n#endif\n") + ")");
  EXPECT_EQ(EvaluateCheck(check, "int x;\n", nullptr).message,
            "figure \"header\": no line of h.h starts with \"#ifndef\"");
}

ZonePolygon Square(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(ZoneOverlapTest, IouOfKnownShapes) {
  const std::array<BinScale, 2> linear{BinScale::kLinear, BinScale::kLinear};
  // Unit squares overlapping by half: |A n B| = 0.5, |A u B| = 1.5, IoU 1/3. The sampling grid
  // resolves it to a sample row/column of 256 (0.4 %).
  constexpr double kGridResolution = 4.0 / kIouSamplesPerAxis;
  EXPECT_NEAR(ZoneIntersectionOverUnion({Square(0, 0, 1, 1)}, {Square(0.5, 0, 1.5, 1)}, linear), 1.0 / 3.0,
              kGridResolution);
  EXPECT_DOUBLE_EQ(ZoneIntersectionOverUnion({Square(0, 0, 1, 1)}, {Square(0, 0, 1, 1)}, linear), 1.0);
  EXPECT_DOUBLE_EQ(ZoneIntersectionOverUnion({Square(0, 0, 1, 1)}, {Square(2, 0, 3, 1)}, linear), 0.0);
  EXPECT_DOUBLE_EQ(ZoneIntersectionOverUnion({}, {Square(2, 0, 3, 1)}, linear), 0.0);
  // On a log axis areas are those of the figure: [1, 10] and [10, 100] in y are equal halves
  // of [1, 100], so A = [0,1] x [1,100] and B = [0,1] x [10,100] have IoU 1/2 (linear: 0.909).
  const std::array<BinScale, 2> log_y{BinScale::kLinear, BinScale::kLog};
  EXPECT_NEAR(ZoneIntersectionOverUnion({Square(0, 1, 1, 100)}, {Square(0, 10, 1, 100)}, log_y), 0.5, kGridResolution);
  EXPECT_NEAR(ZoneIntersectionOverUnion({Square(0, 1, 1, 100)}, {Square(0, 10, 1, 100)}, linear), 90.0 / 99.0,
              kGridResolution);
}

TEST(ZoneOverlapTest, CheckOnZoneDocuments) {
  const nlohmann::json expected = {
      {"schema", "valvemap/zone/1"},
      {"bins", {{{"axis", "dp_Pa"}, {"scale", "linear"}}, {{"axis", "q_m3_per_s"}, {"scale", "linear"}}}},
      {"polygons", {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}}};
  Check check;
  check.figure = "zone";
  check.document = "zone.json";
  check.pointer = "/";
  check.kind = ToleranceKind::kZoneIou;
  check.expected_text = "expected.json";
  check.tolerance = 0.3;
  const std::string measured = R"json({"polygons": [[[0.5, 0], [1.5, 0], [1.5, 1], [0.5, 1]]], "cells": []})json";
  const CheckOutcome pass = EvaluateCheck(check, measured, &expected);
  EXPECT_TRUE(pass.pass) << pass.message;
  EXPECT_FALSE(pass.measured_zone.contains("cells"));  // the outline kept for --update
  check.tolerance = 0.5;
  EXPECT_EQ(EvaluateCheck(check, measured, &expected).message,
            "figure \"zone\": the zone moved: IoU with expected.json below 0.5");
  EXPECT_EQ(EvaluateCheck(check, measured, nullptr).message,
            "figure \"zone\": the expected zone expected.json could not be read");
}

TEST(CheckTest, RoundTripNumbers) {
  for (const double value : {9.5716391482245e-05, -4517.690679350318, 34.0, 0.1, 1e22}) {
    EXPECT_EQ(std::stod(RoundTripNumber(value)), value);
  }
  EXPECT_EQ(RoundTripNumber(34.0), "34");
}

}  // namespace
}  // namespace valvemap::regress

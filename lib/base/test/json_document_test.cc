#include "base/json_document.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "base/atomic_file.h"

namespace valvemap {
namespace {

TEST(SerializeDocument, RefusesNaNAndNamesWhere) {
  nlohmann::ordered_json doc = {{"schema", SchemaName("orifice-model", 1)},
                                {"coefficients", {{"C1", 1.0}, {"C2", std::nan("")}}}};
  const Expected<std::string> text = SerializeDocument(doc);
  ASSERT_FALSE(text.has_value());
  EXPECT_EQ(text.error().message, "refusing to write a non-finite number at /coefficients/C2");
}

TEST(SerializeDocument, DoublesRoundTripExactly) {
  const double value = 2.0661e-11;  // thesis S_optimized C1, SI
  nlohmann::ordered_json doc = {{"schema", "valvemap/test/1"}, {"C1", value}};
  const Expected<std::string> text = SerializeDocument(doc);
  ASSERT_TRUE(text.has_value());
  EXPECT_EQ(nlohmann::ordered_json::parse(*text)["C1"].get<double>(), value);
}

TEST(ReadDocument, ChecksSchemaAndReportsParseErrorLocation) {
  const auto folder = std::filesystem::temp_directory_path() / "valvemap_json_test";
  std::filesystem::create_directories(folder);
  const std::string good = (folder / "good.json").string();
  const std::string bad = (folder / "bad.json").string();
  ASSERT_TRUE(WriteFileAtomically(good, "{\"schema\": \"valvemap/zone/1\"}\n").has_value());
  ASSERT_TRUE(WriteFileAtomically(bad, "{\n  \"schema\": oops\n}\n").has_value());

  EXPECT_TRUE(ReadDocument(good, "zone", 1).has_value());
  const auto wrong_kind = ReadDocument(good, "orifice-model", 1);
  ASSERT_FALSE(wrong_kind.has_value());
  EXPECT_EQ(wrong_kind.error().message, good +
                                            ": expected a document with schema \"valvemap/orifice-model/1\", found "
                                            "\"valvemap/zone/1\"");
  const auto parse_error = ReadDocument(bad, "zone", 1);
  ASSERT_FALSE(parse_error.has_value());
  EXPECT_EQ(parse_error.error().message.rfind(bad + ":2:13: expected valid JSON", 0), 0u)
      << parse_error.error().message;
  std::filesystem::remove_all(folder);
}

// A schema version too long for an int is an unknown version, not a crash (std::stoi used to
// throw std::out_of_range out of the reader). Versions compare as numbers.
TEST(ParseDocument, VersionBeyondAnyIntIsAnUnknownSchema) {
  const auto huge = ParseDocument("{\"schema\": \"valvemap/zone/99999999999999999999\"}", "z.json", "zone", 1);
  ASSERT_FALSE(huge.has_value());
  EXPECT_EQ(huge.error().message,
            "z.json: expected a document with schema \"valvemap/zone/1\", found "
            "\"valvemap/zone/99999999999999999999\"");
  EXPECT_TRUE(ParseDocument("{\"schema\": \"valvemap/zone/9\"}", "z.json", "zone", 10).has_value());
  EXPECT_TRUE(ParseDocument("{\"schema\": \"valvemap/zone/10\"}", "z.json", "zone", 10).has_value());
  EXPECT_FALSE(ParseDocument("{\"schema\": \"valvemap/zone/11\"}", "z.json", "zone", 10).has_value());
  EXPECT_FALSE(ParseDocument("{\"schema\": \"valvemap/zone/0\"}", "z.json", "zone", 10).has_value());
}

// A number beyond double's range is bad input at its place, not an escaping
// nlohmann::json::out_of_range (the documents fuzz harness, fuzz/, found it in a zone document).
TEST(ParseDocument, NumberOverflowIsBadInputAtTheNumber) {
  const std::string text =
      "{\"schema\": \"valvemap/zone/1\",\n \"polygons\": [[[1175550.78125, 7.192801262373374e12794]]]}\n";
  const auto overflow = ParseDocument(text, "zone.json", "zone", 1);
  ASSERT_FALSE(overflow.has_value());
  EXPECT_EQ(overflow.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(overflow.error().message,
            "zone.json:2:32: expected a number within the range of a double ([json.exception.out_of_range.406] "
            "number overflow parsing '7.192801262373374e12794')");
}

// Nesting deeper than any document of ours is bad input at the bracket too deep, not a stack
// overflow when the value is copied or walked (brackets inside strings do not count).
TEST(ParseDocument, NestingBeyondAHundredLevelsIsBadInput) {
  const std::string deep = "{\"schema\": \"valvemap/zone/1\", \"s\": \"[[[\",\n\"a\": " + std::string(300000, '[') +
                           std::string(300000, ']') + "}";
  const auto error = ParseDocument(deep, "deep.json", "zone", 1);
  ASSERT_FALSE(error.has_value());
  EXPECT_EQ(error.error().message, "deep.json:2:105: expected at most 100 levels of nested arrays and objects");
  const std::string hundred =
      "{\"schema\": \"valvemap/zone/1\", \"a\": " + std::string(99, '[') + std::string(99, ']') + "}";
  EXPECT_TRUE(ParseDocument(hundred, "ok.json", "zone", 1).has_value());
}

// A document that is JSON but not an object (an array, a number) has no schema.
TEST(ParseDocument, NonObjectHasNoSchema) {
  const auto array = ParseDocument("[1, 2]", "a.json", "rig", 1);
  ASSERT_FALSE(array.has_value());
  EXPECT_EQ(array.error().message, "a.json: expected a document with schema \"valvemap/rig/1\", found no schema");
}

}  // namespace
}  // namespace valvemap

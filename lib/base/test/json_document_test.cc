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
  EXPECT_EQ(wrong_kind.error().message,
            good + ": expected a document with schema \"valvemap/orifice-model/1\", found "
                   "\"valvemap/zone/1\"");
  const auto parse_error = ReadDocument(bad, "zone", 1);
  ASSERT_FALSE(parse_error.has_value());
  EXPECT_EQ(parse_error.error().message.rfind(bad + ":2:13: expected valid JSON", 0), 0u)
      << parse_error.error().message;
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace valvemap

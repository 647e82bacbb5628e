#include "log/csv_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace valvemap {
namespace {

TEST(FormatRecording, WritesMetadataHeaderAndRowsConvertedFromSi) {
  const std::string text =
      FormatRecording({{"supply pressure", "650 psi"}, {"rig", "bench 2"}}, {{"t", "s", {0.0, 0.001}, 9},
                                                                             {"x", "mm", {0.0, 0.00125}, 9},
                                                                             {"q", "L/min", {1e-3, 5e-4}, 6},
                                                                             {"flag", "", {1.0, 0.0}, 3}});
  // 1e-3 m^3/s = 60 L/min; 5e-4 m^3/s = 30 L/min; 1.25e-3 m = 1.25 mm.
  EXPECT_EQ(text,
            "# supply pressure: 650 psi\n"
            "# rig: bench 2\n"
            "t [s],x [mm],q [L/min],flag\n"
            "0,0,60,1\n"
            "0.001,1.25,30,0\n");
}

TEST(FormatRecording, RoundsToTheRequestedSignificantDigits) {
  const std::string text = FormatRecording({}, {{"p", "Pa", {123456.789}, 4}});
  EXPECT_EQ(text, "p [Pa]\n1.235e+05\n");
}

TEST(FormatRecording, IsByteForByteDeterministic) {
  const std::vector<OutputColumn> columns = {{"dp", "bar", {1.0 / 3.0, 2.0 / 7.0}, 17}};
  EXPECT_EQ(FormatRecording({}, columns), FormatRecording({}, columns));
}

TEST(WriteRecording, WritesTheFormattedTextToTheFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("valvemap_csv_writer_test_" + std::to_string(::getpid()) + ".csv");
  const std::vector<OutputColumn> columns = {{"t", "ms", {0.5}, 9}};
  ASSERT_TRUE(WriteRecording(path.string(), {{"k", "v"}}, columns).has_value());
  std::ifstream file(path);
  std::stringstream content;
  content << file.rdbuf();
  EXPECT_EQ(content.str(), "# k: v\nt [ms]\n500\n");
  std::filesystem::remove(path);
}

TEST(WriteRecording, UnwritableFolderIsAnError) {
  const Expected<void> written = WriteRecording("/nonexistent/folder/out.csv", {}, {{"t", "s", {0.0}, 9}});
  ASSERT_FALSE(written.has_value());
  EXPECT_EQ(written.error().kind, Error::Kind::kBadInput);
}

}  // namespace
}  // namespace valvemap

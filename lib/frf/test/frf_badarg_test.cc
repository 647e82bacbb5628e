// sysid frf's library on bad input: the exact messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "frf/frf_analysis.h"

namespace valvemap {
namespace {

TEST(FrfBadInput, RecordShorterThanOneSegment) {
  const std::vector<double> u(100, 1.0), y(100, 2.0);
  WelchOptions options;
  options.segment_samples = 256;
  Expected<FrequencyResponseEstimate> estimate = EstimateFrequencyResponse({{"short.csv", u, y}}, 1e-3, options);
  ASSERT_FALSE(estimate.has_value());
  EXPECT_EQ(estimate.error().message, "short.csv: 100 samples, shorter than one segment of 256");
}

TEST(FrfBadInput, OverlapOutOfRange) {
  WelchOptions options;
  options.overlap = 1.0;
  ASSERT_FALSE(options.Validate().has_value());
  EXPECT_EQ(options.Validate().error().message, "--overlap must be in [0, 1)");
}

TEST(FrfBadInput, UnknownModelName) {
  const std::vector<double> u(1000, 0.0), y(1000, 0.0);
  FrfOptions options;
  options.model = "q2";
  Expected<FrfAnalysis> analysis = AnalyseFrequencyResponse({{"run.csv", u, y}}, 1e-3, options);
  ASSERT_FALSE(analysis.has_value());
  EXPECT_EQ(analysis.error().kind, Error::Kind::kUsage);
}

TEST(FrfBadInput, FlatInputHasNoExcitation) {
  const std::vector<double> u(1000, 1.0), y(1000, 0.5);
  Expected<FrequencyResponseEstimate> estimate = EstimateFrequencyResponse({{"flat.csv", u, y}}, 1e-3);
  ASSERT_FALSE(estimate.has_value());
  EXPECT_EQ(estimate.error().message, "flat.csv: the input has no excitation above DC");
}

}  // namespace
}  // namespace valvemap

namespace valvemap {
namespace {

TEST(FrfBadInput, ModelDocumentWithAStringCoefficient) {
  const std::string path = (std::filesystem::temp_directory_path() / "frf_badarg_model.json").string();
  std::ofstream(path)
      << R"({"schema": "valvemap/process-model/1", "numerator": ["one"], "denominator": [1, 1], "delay_s": 0})";
  Expected<TimeDomainModel> model = ReadTimeDomainModel(path);
  ASSERT_FALSE(model.has_value());
  EXPECT_EQ(model.error().message.rfind(path + ": a model field is not of its type (", 0), 0u) << model.error().message;
  std::filesystem::remove(path);
}

TEST(FrfBadInput, ModelDocumentOfAnotherKind) {
  const std::string path = (std::filesystem::temp_directory_path() / "frf_badarg_zone.json").string();
  std::ofstream(path) << R"({"schema": "valvemap/zone/1"})";
  Expected<TimeDomainModel> model = ReadTimeDomainModel(path);
  ASSERT_FALSE(model.has_value());
  EXPECT_NE(model.error().message.find("process-model"), std::string::npos) << model.error().message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace valvemap

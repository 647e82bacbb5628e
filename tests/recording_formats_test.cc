// One data set, four file formats, every layout: valvemap fit and zone, sysid step and fit give
// the same numbers whichever file they read (lib/log/recording_reader.h, docs/log-ingestion.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "log/csv_reader.h"
#include "recording_files.h"
#include "sysid/commands.h"
#include "tolerance.h"
#include "tool_run.h"
#include "valvemap/commands.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;

// The four tools compute in double from the same doubles: anything past rounding in the last
// places (the CSV carries 17 significant digits, so exactly the same doubles) is a reader bug.
constexpr double kSameNumbersRelative = 1e-12;

// A bundled recording as the table the writers take: columns as read (derived ones left out),
// values in SI under SI unit names, metadata as written.
testing::TestTable TableOf(const fs::path& csv) {
  std::vector<std::string> warnings;
  Expected<Recording> recording = ReadRecording(csv.string(), {}, &warnings);
  EXPECT_TRUE(recording.has_value()) << csv;
  testing::TestTable table;
  for (std::size_t c = 0; c < recording->fields; ++c) {
    const Column& column = recording->columns[c];
    const std::string unit(column.unit_text.empty() ? "" : SiUnitName(column.unit.quantity));
    table.columns.push_back({column.name, unit, column.values});
  }
  // A MAT-file has one name space: metadata named as a column ("# dp_pilot: primary-stage ...")
  // cannot sit beside it, so the data set leaves it out (of every format alike).
  for (const MetadataEntry& entry : recording->metadata) {
    const auto named = [&](const testing::TableColumn& c) { return c.name == entry.key; };
    if (std::none_of(table.columns.begin(), table.columns.end(), named)) {
      table.metadata.emplace_back(entry.key, entry.text);
    }
  }
  return table;
}

struct Variant {
  std::string name;
  std::string extension;
  std::function<void(const std::string&, const testing::TestTable&)> write;
};

std::vector<Variant> Variants() {
  using testing::Hdf5Layout;
  using testing::MatLayout;
  std::vector<Variant> variants = {{"csv", ".csv", testing::WriteCsv}};
  const std::pair<std::string, MatLayout> mat_layouts[] = {{"vectors", MatLayout::kVectors},
                                                           {"matrix-cell", MatLayout::kMatrixCellNames},
                                                           {"matrix-char", MatLayout::kMatrixCharNames},
                                                           {"struct", MatLayout::kStruct},
                                                           {"simulink", MatLayout::kSimulink}};
  for (const auto& [version_name, version] : {std::pair{"mat5", MAT_FT_MAT5}, std::pair{"mat73", MAT_FT_MAT73}}) {
    for (const auto& [layout_name, layout] : mat_layouts) {
      variants.push_back({std::string(version_name) + "-" + layout_name, ".mat",
                          [layout, version](const std::string& path, const testing::TestTable& table) {
                            testing::WriteMat(path, table, layout, version);
                          }});
    }
  }
  variants.push_back({"hdf5-group", ".h5", [](const std::string& path, const testing::TestTable& table) {
                        testing::WriteHdf5(path, table, Hdf5Layout::kGroup);
                      }});
  variants.push_back({"hdf5-compound", ".hdf5", [](const std::string& path, const testing::TestTable& table) {
                        testing::WriteHdf5(path, table, Hdf5Layout::kCompound);
                      }});
  return variants;
}

// Every number of `actual` against `expected`, provenance aside; strings (file names apart,
// made the same by the caller) and the document's shape must match exactly.
void ExpectSameNumbers(const nlohmann::json& actual, const nlohmann::json& expected, const std::string& where) {
  ASSERT_EQ(actual.type(), expected.type()) << where;
  if (expected.is_object()) {
    ASSERT_EQ(actual.size(), expected.size()) << where;
    for (const auto& [key, value] : expected.items()) {
      if (key == "provenance") continue;
      ASSERT_TRUE(actual.contains(key)) << where << "/" << key;
      ExpectSameNumbers(actual[key], value, where + "/" + key);
    }
  } else if (expected.is_array()) {
    ASSERT_EQ(actual.size(), expected.size()) << where;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ExpectSameNumbers(actual[i], expected[i], where + "/" + std::to_string(i));
    }
  } else if (expected.is_number()) {
    EXPECT_TRUE(testing::IsNearRelative(actual.get<double>(), expected.get<double>(), kSameNumbersRelative, where));
  } else {
    EXPECT_EQ(actual, expected) << where;
  }
}

struct Outputs {
  std::vector<nlohmann::json> documents;  // fit, zone, sysid step, sysid fit
  std::vector<int> codes;
};

const cli::Tool kValvemap{"valvemap", "test", {SetupMapFitCommand, SetupZoneCommand}};
const cli::Tool kSysid{"sysid", "test", {SetupStepCommand, SetupFitCommand}};

// Writes the data set into `dir` as `variant` and runs the four tools on it.
Outputs RunVariant(const Variant& variant, const fs::path& dir) {
  const fs::path data = fs::path(VALVEMAP_SOURCE_DIR) / "data";
  fs::create_directories(dir);
  std::vector<std::string> static_runs, map_runs;
  for (const char* folder : {"sim-static", "sim-lowflow"}) {
    std::vector<fs::path> csvs;
    for (const auto& entry : fs::directory_iterator(data / folder)) csvs.push_back(entry.path());
    std::sort(csvs.begin(), csvs.end());
    for (const fs::path& csv : csvs) {
      const std::string path = (dir / csv.stem()).string() + variant.extension;
      variant.write(path, TableOf(csv));
      map_runs.push_back(path);
      if (std::string(folder) == "sim-static") static_runs.push_back(path);
    }
  }
  const std::string step = (dir / "primary-step").string() + variant.extension;
  variant.write(step, TableOf(data / "sim-primary" / "primary-step_0.5V.csv"));
  const std::string model = (dir / "model.json").string();

  const std::vector<std::pair<const cli::Tool*, std::vector<std::string>>> runs = {
      {&kValvemap,
       [&] {
         std::vector<std::string> args = {"fit", "-o", model, "--json"};
         args.insert(args.end(), map_runs.begin(), map_runs.end());
         return args;
       }()},
      {&kValvemap,
       [&] {
         std::vector<std::string> args = {"zone", model, "--json"};
         args.insert(args.end(), static_runs.begin(), static_runs.end());
         return args;
       }()},
      {&kSysid, {"step", step, "--free-gain", "--min-fit", "0", "--json"}},
      {&kSysid, {"fit", step, "--input", "v", "--output", "dp_pilot", "--json"}},
  };
  Outputs outputs;
  for (const auto& [tool, args] : runs) {
    std::string printed;
    outputs.codes.push_back(testing::RunToolOn(*tool, args, &printed));
    // File names differ by folder and extension only: take them out before comparing.
    for (const std::string& prefix : {dir.string() + "/"}) {
      for (std::size_t at; (at = printed.find(prefix)) != std::string::npos;) printed.erase(at, prefix.size());
    }
    for (std::size_t at; (at = printed.find(variant.extension + "\"")) != std::string::npos;) {
      printed.replace(at, variant.extension.size(), ".EXT");
    }
    outputs.documents.push_back(printed.empty() ? nlohmann::json() : nlohmann::json::parse(printed));
  }
  return outputs;
}

TEST(RecordingFormats, EveryFormatAndLayoutGivesTheCsvNumbers) {
  const fs::path root = fs::temp_directory_path() / ("valvemap-formats-" + std::to_string(::getpid()));
  const std::vector<Variant> variants = Variants();
  const Outputs csv = RunVariant(variants.front(), root / variants.front().name);
  const char* kSteps[] = {"valvemap fit", "valvemap zone", "sysid step", "sysid fit"};
  for (std::size_t s = 0; s < 4; ++s) {
    ASSERT_EQ(csv.codes[s], 0) << kSteps[s] << " on the CSV files";
    ASSERT_TRUE(csv.documents[s].is_object()) << kSteps[s];
  }
  for (std::size_t v = 1; v < variants.size(); ++v) {
    SCOPED_TRACE(variants[v].name);
    const Outputs outputs = RunVariant(variants[v], root / variants[v].name);
    for (std::size_t s = 0; s < 4; ++s) {
      EXPECT_EQ(outputs.codes[s], csv.codes[s]) << kSteps[s];
      ExpectSameNumbers(outputs.documents[s], csv.documents[s], std::string(kSteps[s]) + ":");
    }
  }
  fs::remove_all(root);
}

// A partial read never yields a partial output: one truncated MAT-file among good ones and
// valvemap fit exits 3 naming it, with no model written.
TEST(RecordingFormats, ATruncatedFileStopsTheFitAndWritesNothing) {
  const fs::path dir = fs::temp_directory_path() / ("valvemap-partial-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path data = fs::path(VALVEMAP_SOURCE_DIR) / "data/sim-static";
  std::vector<std::string> args = {"fit", "-o", (dir / "model.json").string()};
  for (const auto& entry : fs::directory_iterator(data)) {
    const std::string path = (dir / entry.path().stem()).string() + ".mat";
    testing::WriteMat(path, TableOf(entry.path()), testing::MatLayout::kStruct, MAT_FT_MAT5);
    args.push_back(path);
  }
  const std::string last = args.back();
  std::string bytes;
  {
    std::ifstream in(last, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(last, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 100);
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(testing::RunToolOn(kValvemap, args), 3);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("valvemap fit: " + last + ": truncated: element 1 at byte 128 declares "), std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "model.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace valvemap

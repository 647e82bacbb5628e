// The MAT and HDF5 readers, layout by layout: the values, units, roles, metadata and variable
// names a small table written through matio or the HDF5 C API comes back with.
#include "log/recording_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "log/recording_format.h"
#include "recording_files.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("valvemap-reader-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// t [s], x [mm], dp [MPa], q [L/min]: units the reader must convert, so a unit dropped anywhere
// shows as a factor of 1000 or 60000.
testing::TestTable SmallTable() {
  testing::TestTable table;
  table.columns = {{"t", "s", {0.0, 0.5, 1.0}},
                   {"x", "mm", {1.0, 2.0, 3.0}},
                   {"dp", "MPa", {2.0, 4.0, 6.0}},
                   {"q", "L/min", {6.0, 12.0, 18.0}}};
  table.metadata = {{"supply_pressure", "6.89 MPa"}, {"operator", "rig 2"}};
  return table;
}

Recording ReadOk(const fs::path& path) {
  std::vector<std::string> warnings;
  Expected<Recording> recording = ReadRecordingFile(path.string(), {}, &warnings);
  EXPECT_TRUE(recording.has_value()) << (recording ? "" : recording.error().message);
  return recording ? *recording : Recording{};
}

// Exactly the SI doubles the unit map gives (Unit::ToSi), metadata parsed as in CSV.
void ExpectSmallTable(const Recording& r, const std::string& x_variable) {
  ASSERT_EQ(r.rows, 3u);
  const std::vector<double> x(r.Values(Role::kSpool).begin(), r.Values(Role::kSpool).end());
  EXPECT_EQ(x, (std::vector<double>{1.0 * 1e-3, 2.0 * 1e-3, 3.0 * 1e-3}));
  EXPECT_EQ(r.Values(Role::kPressureDrop)[2], 6.0 * 1e6);
  EXPECT_EQ(r.Values(Role::kFlow)[1], ParseUnit("L/min")->ToSi(12.0));
  EXPECT_EQ(r.Values(Role::kTime)[2], 1.0);
  ASSERT_TRUE(r.MetadataValue("supply_pressure").has_value());
  EXPECT_EQ(*r.MetadataValue("supply_pressure"), 6.89e6);
  ASSERT_NE(r.FindMetadata("operator"), nullptr);
  EXPECT_EQ(r.FindMetadata("operator")->text, "rig 2");
  EXPECT_EQ(r.Find(Role::kSpool)->variable, x_variable);
}

struct MatCase {
  testing::MatLayout layout;
  std::string x_variable;
};

const MatCase kMatCases[] = {
    {testing::MatLayout::kVectors, "x"},
    {testing::MatLayout::kMatrixCellNames, "data(:,2)"},
    {testing::MatLayout::kMatrixCharNames, "data(:,2)"},
    {testing::MatLayout::kStruct, "run.x"},
    {testing::MatLayout::kSimulink, "log.signals(1).values"},
};

TEST(RecordingReader, EveryMatLayoutInV5AndV73) {
  for (const auto& [version, format] :
       {std::pair{MAT_FT_MAT5, RecordingFormat::kMat5}, std::pair{MAT_FT_MAT73, RecordingFormat::kMat73}}) {
    for (const MatCase& c : kMatCases) {
      SCOPED_TRACE(std::string(ToString(format)) + " layout " + std::to_string(static_cast<int>(c.layout)));
      const fs::path path = Scratch("small.mat");
      testing::WriteMat(path.string(), SmallTable(), c.layout, version);
      std::ifstream in(path, std::ios::binary);
      const std::string bytes(std::istreambuf_iterator<char>(in), {});
      EXPECT_EQ(DetectRecordingFormat(bytes.substr(0, kFormatProbeBytes)), format);
      ExpectSmallTable(ReadOk(path), c.x_variable);
    }
  }
}

TEST(RecordingReader, Hdf5GroupAndCompoundTable) {
  const fs::path group = Scratch("group.h5");
  testing::WriteHdf5(group.string(), SmallTable(), testing::Hdf5Layout::kGroup);
  ExpectSmallTable(ReadOk(group), "/run/x");
  const fs::path compound = Scratch("compound.hdf5");
  testing::WriteHdf5(compound.string(), SmallTable(), testing::Hdf5Layout::kCompound);
  ExpectSmallTable(ReadOk(compound), "/table.x [mm]");
}

// Chosen by content: a MAT-file named .csv is read as MAT, a CSV named .h5 as CSV.
TEST(RecordingReader, FormatComesFromTheBytesNotTheName) {
  const fs::path mat_named_csv = Scratch("really-mat.csv");
  testing::WriteMat(mat_named_csv.string(), SmallTable(), testing::MatLayout::kStruct, MAT_FT_MAT5);
  ExpectSmallTable(ReadOk(mat_named_csv), "run.x");
  const fs::path csv_named_h5 = Scratch("really-csv.h5");
  testing::WriteCsv(csv_named_h5.string(), SmallTable());
  const Recording csv = ReadOk(csv_named_h5);
  EXPECT_EQ(csv.Values(Role::kSpool)[2], 3.0 * 1e-3);
  EXPECT_EQ(csv.Find(Role::kSpool)->variable, "");
}

// The in-memory entry point (the fuzz harness's) reads what the file reader reads.
TEST(RecordingReader, BytesInMemoryReadAsTheFile) {
  const fs::path path = Scratch("memory.mat");
  testing::WriteMat(path.string(), SmallTable(), testing::MatLayout::kSimulink, MAT_FT_MAT73);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  std::vector<std::string> warnings;
  Expected<Recording> recording = ParseRecordingBytes(bytes, "memory.mat", {}, &warnings);
  ASSERT_TRUE(recording.has_value()) << recording.error().message;
  EXPECT_EQ(recording->source, "memory.mat");
  ExpectSmallTable(*recording, "log.signals(1).values");
}

// The Linköping actuator (big-endian MAT v4 beside its CSV, data/external/.../SOURCE.md): every
// variable of the MAT-file is the CSV column of its name, value for value.
TEST(RecordingReader, LinkopingActuatorMat4EqualsItsCsv) {
  const fs::path dir = fs::path(VALVEMAP_SOURCE_DIR) / "data/external/hydraulic-actuator-sjoberg";
  const Recording mat = ReadOk(dir / "actuator.mat");
  const Recording csv = ReadOk(dir / "actuator.csv");
  ASSERT_EQ(mat.columns.size(), 3u);  // x, u, p; the CSV adds the sample index k
  ASSERT_EQ(mat.rows, 1024u);
  for (const Column& column : mat.columns) {
    SCOPED_TRACE(column.header);
    const auto same = std::find_if(csv.columns.begin(), csv.columns.end(),
                                   [&](const Column& other) { return other.header == column.header; });
    ASSERT_NE(same, csv.columns.end());
    EXPECT_EQ(column.values, same->values);
    EXPECT_EQ(column.role, same->role);
  }
}

// MAT v4 has no magic: a little-endian file (matio writes the host's order) is found by the
// structure of its first record, as the big-endian actuator file is.
TEST(RecordingReader, LittleEndianMat4ByStructure) {
  const fs::path path = Scratch("small4.mat");
  mat_t* file = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT4);
  ASSERT_NE(file, nullptr);
  for (const testing::TableColumn& column : SmallTable().columns) {
    size_t dims[2] = {column.values.size(), 1};
    matvar_t* variable = Mat_VarCreate(column.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                       const_cast<double*>(column.values.data()), 0);
    ASSERT_EQ(Mat_VarWrite(file, variable, MAT_COMPRESSION_NONE), 0);
    Mat_VarFree(variable);
  }
  Mat_Close(file);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(DetectRecordingFormat(bytes), RecordingFormat::kMat4);
  std::vector<std::string> warnings;
  ReadOptions options;
  options.unit_overrides = {{Role::kSpool, "mm"}};
  Expected<Recording> recording = ReadRecordingFile(path.string(), options, &warnings);
  ASSERT_TRUE(recording.has_value()) << recording.error().message;
  EXPECT_EQ(recording->Values(Role::kSpool)[2], 3.0 * 1e-3);  // --unit applies as for CSV
  EXPECT_EQ(recording->Values(Role::kTime)[1], 0.5);
}

// A Simulink signal logged as an n x m matrix is m columns, "p(1) [bar]" ... "p(m) [bar]".
TEST(RecordingReader, SimulinkMatrixSignalIsOneColumnPerElement) {
  const fs::path path = Scratch("simulink-matrix.mat");
  mat_t* file = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
  const char* log_fields[] = {"time", "signals", nullptr};
  const char* signal_fields[] = {"values", "label", nullptr};
  size_t one[2] = {1, 1};
  matvar_t* log = Mat_VarCreateStruct2("log", 2, one, log_fields);
  matvar_t* signals = Mat_VarCreateStruct2(nullptr, 2, one, signal_fields);
  std::vector<double> time = {0.0, 0.1, 0.2}, pressures = {1, 2, 3, 10, 20, 30};
  size_t time_dims[2] = {3, 1}, pressure_dims[2] = {3, 2};
  const std::string label = "p [bar]";
  size_t label_dims[2] = {1, label.size()};
  Mat_VarSetStructFieldByName(log, "time", 0,
                              Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, time_dims, time.data(), 0));
  Mat_VarSetStructFieldByName(
      signals, "values", 0, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, pressure_dims, pressures.data(), 0));
  Mat_VarSetStructFieldByName(
      signals, "label", 0,
      Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, label_dims, const_cast<char*>(label.data()), 0));
  Mat_VarSetStructFieldByName(log, "signals", 0, signals);
  ASSERT_EQ(Mat_VarWrite(file, log, MAT_COMPRESSION_ZLIB), 0);
  Mat_VarFree(log);
  Mat_Close(file);
  const Recording r = ReadOk(path);
  ASSERT_EQ(r.columns.size(), 3u);
  EXPECT_EQ(r.columns[1].header, "p(1) [bar]");
  EXPECT_EQ(r.columns[2].header, "p(2) [bar]");
  EXPECT_EQ(r.columns[2].values, (std::vector<double>{10e5, 20e5, 30e5}));
  EXPECT_EQ(r.columns[0].values, time);
}

}  // namespace
}  // namespace valvemap

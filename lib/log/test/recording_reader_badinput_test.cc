// Bad MAT and HDF5 input: exit-3 errors with their exact texts, and never a partial recording.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "log/recording_reader.h"
#include "recording_files.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("valvemap-badinput-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void Put(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The error reading `path` gives; it must be bad input (exit 3), with no recording.
std::string ErrorOf(const fs::path& path, const ReadOptions& options = {}) {
  std::vector<std::string> warnings;
  Expected<Recording> recording = ReadRecordingFile(path.string(), options, &warnings);
  EXPECT_FALSE(recording.has_value()) << path;
  if (recording) return "";
  EXPECT_EQ(recording.error().kind, Error::Kind::kBadInput);
  return recording.error().message;
}

std::vector<double> Ramp(std::size_t n, double step) {
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = step * static_cast<double>(i);
  return values;
}

// 1441 samples, as a static-flow run of the bundled data.
testing::TestTable Run1441() {
  testing::TestTable table;
  table.columns = {{"t", "s", Ramp(1441, 0.05)}, {"x", "mm", Ramp(1441, 1e-3)}};
  return table;
}

void WriteWith(const fs::path& path, const testing::TestTable& table, matvar_t* extra) {
  testing::WriteMat(path.string(), table, testing::MatLayout::kVectors, MAT_FT_MAT5);
  mat_t* file = Mat_Open(path.string().c_str(), MAT_ACC_RDWR);
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(Mat_VarWrite(file, extra, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(extra);
  Mat_Close(file);
}

TEST(RecordingReaderBadInput, ComplexMatrixWhereAVectorBelongs) {
  const fs::path path = Scratch("complex.mat");
  std::vector<double> re(6, 1.0), im(6, 2.0);
  mat_complex_split_t split{re.data(), im.data()};
  size_t dims[2] = {3, 2};
  WriteWith(path, Run1441(), Mat_VarCreate("q", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &split, MAT_F_COMPLEX));
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": variable 'q': expected a real vector of 1441 values, got a 3x2 complex matrix");
}

TEST(RecordingReaderBadInput, MismatchedLengths) {
  const fs::path path = Scratch("lengths.mat");
  std::vector<double> q = Ramp(1440, 1.0);
  size_t dims[2] = {1440, 1};
  WriteWith(path, Run1441(), Mat_VarCreate("q", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, q.data(), 0));
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": variable 'q': expected a real vector of 1441 values, got a real vector of 1440 values");
}

TEST(RecordingReaderBadInput, EmptyStruct) {
  const fs::path path = Scratch("empty-struct.mat");
  mat_t* file = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
  size_t dims[2] = {1, 1};
  matvar_t* run = Mat_VarCreateStruct2("run", 2, dims, nullptr);
  ASSERT_EQ(Mat_VarWrite(file, run, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(run);
  Mat_Close(file);
  EXPECT_EQ(ErrorOf(path), path.string() +
                               ": variable 'run': expected a struct of equal-length vectors, got a 1x1 "
                               "struct with no fields");
}

// A MAT v5 element is tag (type, size) + size bytes: cut inside the first, the file says so.
// A vector 't' of 1441 doubles: flags 16 + dims 16 + name 8 (small element) + data tag 8 +
// 11528 = 11576 bytes after the tag at byte 128 (the header).
TEST(RecordingReaderBadInput, TruncatedMat5) {
  const fs::path whole = Scratch("whole.mat");
  testing::TestTable table;
  table.columns = {{"t", "s", Ramp(1441, 0.05)}};
  testing::WriteMat(whole.string(), table, testing::MatLayout::kVectors, MAT_FT_MAT5);
  const fs::path cut = Scratch("truncated.mat");
  Put(cut, Bytes(whole).substr(0, 128 + 8 + 5000));
  EXPECT_EQ(ErrorOf(cut), cut.string() + ": truncated: element 1 at byte 128 declares 11576 bytes, 5000 follow");
}

// MAT v4 records: 20-byte header + "p\0" + 1024 doubles; the third starts at 2 x 8214 = 16428.
TEST(RecordingReaderBadInput, TruncatedMat4) {
  const fs::path cut = Scratch("actuator-cut.mat");
  Put(cut,
      Bytes(fs::path(VALVEMAP_SOURCE_DIR) / "data/external/hydraulic-actuator-sjoberg/actuator.mat").substr(0, 20000));
  EXPECT_EQ(ErrorOf(cut),
            cut.string() + ": truncated: variable 'p' at byte 16428 needs 8192 bytes of data, 3550 follow");
}

TEST(RecordingReaderBadInput, WrongEndianIndicator) {
  const fs::path path = Scratch("endian.mat");
  testing::WriteMat(path.string(), Run1441(), testing::MatLayout::kVectors, MAT_FT_MAT5);
  std::string bytes = Bytes(path);
  bytes[126] = 'X';
  bytes[127] = 'Y';
  Put(path, bytes);
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": MAT-file header: endian indicator \"XY\" at byte 126, expected \"IM\" or \"MI\"");
}

TEST(RecordingReaderBadInput, BinaryThatIsNoKnownFormat) {
  const fs::path path = Scratch("noise.h5");
  Put(path, std::string("\x89HDF\r\n\x1b\n", 8) + std::string(600, '\0'));  // one signature byte off
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": not a recording: binary, with no MAT-file header, HDF5 signature or MAT v4 record");
}

// A zlib stream with its middle overwritten: the layout check inflates it first and names the
// element and zlib's reason.
TEST(RecordingReaderBadInput, CorruptCompressedElement) {
  const fs::path path = Scratch("corrupt.mat");
  mat_t* file = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
  std::vector<double> t = Ramp(1441, 0.05);
  size_t dims[2] = {1441, 1};
  matvar_t* variable = Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, t.data(), 0);
  ASSERT_EQ(Mat_VarWrite(file, variable, MAT_COMPRESSION_ZLIB), 0);
  Mat_VarFree(variable);
  Mat_Close(file);
  std::string bytes = Bytes(path);
  for (std::size_t i = 128 + 8 + 2; i < bytes.size() - 8; ++i) bytes[i] = static_cast<char>(0xA5 ^ i);
  Put(path, bytes);
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": element 1 at byte 128: a corrupt compressed element (zlib: invalid block type)");
}

// The libFuzzer harness's findings (fuzz/recording_bytes_fuzzer.cc), kept as found: matio
// allocated what a corrupt header promised (2 GB for the first) before reading the data behind
// it; the layout check now refuses them first. The first file's fourth variable 'q' says
// 8x33554432 doubles in a 112-byte element; the second's compressed element fails zlib's
// Adler-32 check, which matio does not make.
TEST(RecordingReaderBadInput, FuzzFindingsOfPromisedGigabytes) {
  const fs::path data = fs::path(VALVEMAP_SOURCE_DIR) / "lib/log/test/data";
  const fs::path dims = data / "fuzz-mat5-dims-promise-2GB.mat";
  EXPECT_EQ(ErrorOf(dims), dims.string() +
                               ": element 4 at byte 488: variable 'q' declares 8x33554432 values, its 112 "
                               "bytes hold at most 112");
  const fs::path second = data / "fuzz-mat5-zlib-bad-checksum.mat";
  EXPECT_EQ(ErrorOf(second),
            second.string() + ": element 1 at byte 128: a corrupt compressed element (zlib: incorrect data check)");
  // matio leaves the fourth variable, a char array, without dimensions (UBSan: a load of null).
  const fs::path no_dims = data / "fuzz-mat5-char-without-dimensions.mat";
  EXPECT_EQ(ErrorOf(no_dims), no_dims.string() + ": element 4 at byte 488: no dimensions (a corrupt element)");
  // A 1x17 char array (its name empty) whose UTF-8 data declares 1,730,181,137 bytes: matio
  // allocated them.
  const fs::path text = data / "fuzz-mat5-char-data-promise-1.7GB.mat";
  EXPECT_EQ(ErrorOf(text),
            text.string() + ": element 2 at byte 440: variable '': its data declares 1730181137 bytes, 24 follow");
}

// The same promise one struct deep and inside a compressed element: the walk inflates the
// element and descends into its fields. run.q: 1441x1 doubles, its rows patched to 2^30;
// its element: flags 16 + dims 16 + empty name 8 + data tag 8 + 11528 bytes = 11576.
TEST(RecordingReaderBadInput, PromiseInsideACompressedStruct) {
  const fs::path path = Scratch("promise.mat");
  std::vector<double> t = Ramp(1441, 0.05), q = Ramp(1441, 1e-3);
  size_t dims[2] = {1441, 1};
  size_t one[2] = {1, 1};
  const char* fields[] = {"t", "q"};
  matvar_t* run = Mat_VarCreateStruct("run", 2, one, fields, 2);
  Mat_VarSetStructFieldByName(run, "t", 0, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, t.data(), 0));
  Mat_VarSetStructFieldByName(run, "q", 0, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, q.data(), 0));
  mat_t* file = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_EQ(Mat_VarWrite(file, run, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(run);
  Mat_Close(file);
  // The second field's dimensions: the second int32 pair 1441, 1 after the struct's own 1, 1.
  std::string bytes = Bytes(path);
  const std::string rows("\xa1\x05\x00\x00\x01\x00\x00\x00", 8);
  const std::size_t first = bytes.find(rows), second = bytes.find(rows, first + 1);
  ASSERT_NE(second, std::string::npos);
  bytes.replace(second, 4, std::string("\x00\x00\x00\x40", 4));
  // Recompressed as one miCOMPRESSED element (type 15) after the 128-byte header.
  const std::string matrix = bytes.substr(128);
  uLongf packed_size = compressBound(matrix.size());
  std::string packed(packed_size, '\0');
  ASSERT_EQ(compress(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                     reinterpret_cast<const Bytef*>(matrix.data()), matrix.size()),
            Z_OK);
  packed.resize(packed_size);
  const auto word = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  Put(path, bytes.substr(0, 128) + word(15) + word(static_cast<std::uint32_t>(packed.size())) + packed);
  EXPECT_EQ(ErrorOf(path), path.string() +
                               ": element 1 at byte 128: variable 'run.q' declares 1073741824x1 values, its "
                               "11576 bytes hold at most 11576");
}

// HDF5 names the cut itself: its end of file against the one its superblock stored (in a
// v7.3 file, counted from the superblock after the 512-byte user block).
TEST(RecordingReaderBadInput, TruncatedHdf5AndMat73) {
  const fs::path whole = Scratch("whole.h5");
  testing::WriteHdf5(whole.string(), Run1441(), testing::Hdf5Layout::kGroup);
  const fs::path cut = Scratch("truncated.h5");
  const std::string bytes = Bytes(whole);
  Put(cut, bytes.substr(0, bytes.size() / 2));
  EXPECT_EQ(ErrorOf(cut), cut.string() +
                              ": cannot be read as HDF5: truncated file: eof = " + std::to_string(bytes.size() / 2) +
                              ", sblock->base_addr = 0, stored_eof = " + std::to_string(bytes.size()));

  const fs::path whole73 = Scratch("whole73.mat");
  testing::WriteMat(whole73.string(), Run1441(), testing::MatLayout::kVectors, MAT_FT_MAT73);
  const fs::path cut73 = Scratch("truncated73.mat");
  const std::string bytes73 = Bytes(whole73);
  Put(cut73, bytes73.substr(0, bytes73.size() / 2));
  EXPECT_EQ(ErrorOf(cut73), cut73.string() + ": cannot be read as MAT v7.3: truncated file: eof = " +
                                std::to_string(bytes73.size() / 2 - 512) +
                                ", sblock->base_addr = 512, stored_eof = " + std::to_string(bytes73.size()));
}

TEST(RecordingReaderBadInput, UnitsAndRolesAsForCsv) {
  testing::TestTable table = Run1441();
  table.columns[1].unit = "furlong";
  const fs::path path = Scratch("furlong.h5");
  testing::WriteHdf5(path.string(), table, testing::Hdf5Layout::kGroup);
  EXPECT_EQ(ErrorOf(path), path.string() + ": variable '/run/x': " + ParseUnit("furlong").error().message);

  table.columns[1].unit = "psi";
  testing::WriteHdf5(path.string(), table, testing::Hdf5Layout::kGroup);
  EXPECT_EQ(ErrorOf(path), path.string() +
                               ": variable '/run/x': column \"x\": unit \"psi\" is a pressure unit; role "
                               "'x' needs a length unit");

  ReadOptions needs_flow;
  needs_flow.required_roles = {Role::kSpool, Role::kFlow};
  table.columns[1].unit = "mm";
  testing::WriteHdf5(path.string(), table, testing::Hdf5Layout::kGroup);
  EXPECT_EQ(ErrorOf(path, needs_flow),
            path.string() + ": missing column for role 'q' (needed: x, q; headers found: \"t\", \"x\")");
}

TEST(RecordingReaderBadInput, TimeNotIncreasingAndStrictNaN) {
  testing::TestTable table = Run1441();
  table.columns[0].values[3] = table.columns[0].values[2];
  const fs::path path = Scratch("time.mat");
  testing::WriteMat(path.string(), table, testing::MatLayout::kStruct, MAT_FT_MAT5);
  EXPECT_EQ(ErrorOf(path),
            path.string() + ": variable 'run.t': time not strictly increasing (t = 0.1 s after 0.1 s, sample 4)");

  table = Run1441();
  table.columns[1].values[16] = std::nan("");
  testing::WriteMat(path.string(), table, testing::MatLayout::kStruct, MAT_FT_MAT5);
  ReadOptions strict;
  strict.strict = true;
  EXPECT_EQ(ErrorOf(path, strict), path.string() + ": variable 'run.x': NaN at sample 17 (--strict)");
  std::vector<std::string> warnings;
  Expected<Recording> dropped = ReadRecordingFile(path.string(), {}, &warnings);
  ASSERT_TRUE(dropped.has_value());
  EXPECT_EQ(dropped->rows, 1440u);
  EXPECT_EQ(dropped->dropped_rows, 1u);
}

}  // namespace
}  // namespace valvemap

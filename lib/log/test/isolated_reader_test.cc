// The child-process reader (log/isolated_reader.h): what the child returns arrives whole, and a
// child that dies is bad input naming how it died. The children are isolated_child (their
// behaviours) and valvemap-read (the fuzz findings).
#include "log/isolated_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "log/recording_reader.h"

namespace valvemap {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// isolated_child (lib/log/test/isolated_child.cc) run as the reading process, behaving as `what`.
Expected<SignalTable> ReadFromChild(const std::string& what, std::size_t file_bytes, const std::string& failure_prefix,
                                    std::vector<std::string>* warnings) {
  return ReadIsolated({VALVEMAP_ISOLATED_CHILD, what, std::to_string(file_bytes)}, file_bytes, failure_prefix,
                      "HDF5 library", warnings);
}

// Every byte of every field and value crosses the pipe: the same doubles bit for bit.
TEST(IsolatedReader, TableAndWarningsArriveWhole) {
  std::vector<std::string> warnings{"before"};
  Expected<SignalTable> table = ReadFromChild("table", 1000, "file: cannot be read as HDF5", &warnings);
  ASSERT_TRUE(table.has_value()) << table.error().message;
  const std::vector<NamedSignal> expected = {{"spool [mm]", "", "log.signals(1).values", {0.0, 0.125, -1e-300, 1e300}},
                                             {"q", "L/min", "q", {1.0, 2.0, 3.0, 4.0}}};
  ASSERT_EQ(table->signals.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(table->signals[s].header, expected[s].header);
    EXPECT_EQ(table->signals[s].unit, expected[s].unit);
    EXPECT_EQ(table->signals[s].variable, expected[s].variable);
    EXPECT_EQ(table->signals[s].values, expected[s].values);
  }
  ASSERT_EQ(table->texts.size(), 2u);
  EXPECT_EQ(table->texts[0].key, "supply_pressure");
  EXPECT_EQ(table->texts[0].text, "6.89 MPa");
  EXPECT_EQ(table->texts[1].text, "");
  EXPECT_EQ(warnings, (std::vector<std::string>{"before", "file: variable 'c' (a 1x2 cell array) not used"}));
}

TEST(IsolatedReader, TheReadersOwnErrorPassesThrough) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadFromChild("usage-error", 1000, "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(table.error().message, "bad --unit");
}

TEST(IsolatedReader, AChildThatDiesIsBadInput) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadFromChild("kill", 1000, "file: cannot be read as MAT v7.3", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(table.error().message,
            "file: cannot be read as MAT v7.3: the HDF5 library failed on it (killed by signal 9, Killed)");
}

// A child that never answers is stopped at the wall-time limit (20 s for a small file).
TEST(IsolatedReader, AChildThatHangsIsStopped) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadFromChild("hang", 1000, "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().message,
            "file: cannot be read as HDF5: the HDF5 library failed on it (still reading after 20 s)");
}

// The address-space limit: 4 GiB plus 16 times the file. A sanitizer build has none (its
// shadow memory needs the address space), so there the allocation would succeed.
TEST(IsolatedReader, MemoryBeyondTheLimitIsBadInput) {
  if (kSanitized) GTEST_SKIP() << "no address-space limit under the sanitizers";
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadFromChild("huge", 1 << 20, "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().message,
            "file: cannot be read as HDF5: it needs more memory than the reader allows (4112 MiB)");
}

// The reading process is found through VALVEMAP_READ (set for every test by CTest) or beside
// the running executable; where it is not, the recording is bad input saying so.
TEST(IsolatedReader, AMissingReadingProcessIsNamed) {
  const std::filesystem::path data = std::filesystem::path(VALVEMAP_SOURCE_DIR) / "lib/log/test/data";
  const std::string file = (data / "fuzz-mat73-promise-11GB.mat").string();
  const char* const was = std::getenv("VALVEMAP_READ");
  const std::string saved = was == nullptr ? "" : was;
  ::setenv("VALVEMAP_READ", "/nonexistent/valvemap-read", 1);
  std::vector<std::string> warnings;
  Expected<Recording> read = ReadRecordingFile(file, {}, &warnings);
  ::unsetenv("VALVEMAP_READ");
  Expected<Recording> beside = ReadRecordingFile(file, {}, &warnings);
  if (was != nullptr) ::setenv("VALVEMAP_READ", saved.c_str(), 1);
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(
      read.error().message,
      file + ": cannot be read as MAT v7.3: valvemap-read not found at /nonexistent/valvemap-read (VALVEMAP_READ)");
  ASSERT_FALSE(beside.has_value());
  EXPECT_EQ(beside.error().message, file + ": cannot be read as MAT v7.3: valvemap-read not found beside " +
                                        std::filesystem::read_symlink("/proc/self/exe").parent_path().string());
}

// Fuzz findings in the MAT v7.3 path (fuzz/recording_bytes_fuzzer.cc), kept as found. The
// first overflows a heap buffer inside libhdf5 (ASan: heap-buffer-overflow, SEGV); the second
// makes matio ask for 11,811,160,128 bytes. Under ASan the child's report ends the first, with
// exit status 1. In a Release build it does not fault, and what the reader then makes of the
// overrun buffer is not defined (a name with a stray byte, here): bad input is what holds.
TEST(IsolatedReader, FuzzFindingsInsideLibhdf5AreBadInput) {
  const std::filesystem::path data = std::filesystem::path(VALVEMAP_SOURCE_DIR) / "lib/log/test/data";
  std::vector<std::string> warnings;
  const std::string overflow = (data / "fuzz-mat73-hdf5-heap-overflow.mat").string();
  Expected<Recording> read = ReadRecordingFile(overflow, {}, &warnings);
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().kind, Error::Kind::kBadInput);
  if (kSanitized) {
    EXPECT_EQ(read.error().message,
              overflow + ": cannot be read as MAT v7.3: the HDF5 library failed on it (exit status 1)");
  } else {
    EXPECT_EQ(read.error().message.rfind(overflow + ": variable '", 0), 0u) << read.error().message;
  }
  if (kSanitized) return;  // the second's 11 GB would be granted there
  const std::string promise = (data / "fuzz-mat73-promise-11GB.mat").string();
  read = ReadRecordingFile(promise, {}, &warnings);
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message,
            promise + ": variable 't': expected a real vector of 8 values, got a 8x184549377 real matrix");
}

}  // namespace
}  // namespace valvemap

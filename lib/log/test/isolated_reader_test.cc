// The child-process reader (log/isolated_reader.h): what the child returns arrives whole, and a
// child that dies is bad input naming how it died.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>

#include <unistd.h>

#include "log/isolated_reader.h"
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

SignalTable TwoSignals() {
  SignalTable table;
  table.signals = {{"spool [mm]", "", "log.signals(1).values", {0.0, 0.125, -1e-300, 1e300}},
                   {"q", "L/min", "q", {1.0, 2.0, 3.0, 4.0}}};
  table.texts = {{"supply_pressure", "6.89 MPa"}, {"rig", ""}};
  return table;
}

// Every byte of every field and value crosses the pipe: the same doubles bit for bit.
TEST(IsolatedReader, TableAndWarningsArriveWhole) {
  std::vector<std::string> warnings{"before"};
  Expected<SignalTable> table = ReadIsolated(
      [](std::vector<std::string>* said) -> Expected<SignalTable> {
        said->push_back("file: variable 'c' (a 1x2 cell array) not used");
        return TwoSignals();
      },
      1000, "file: cannot be read as HDF5", &warnings);
  ASSERT_TRUE(table.has_value()) << table.error().message;
  const SignalTable expected = TwoSignals();
  ASSERT_EQ(table->signals.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(table->signals[s].header, expected.signals[s].header);
    EXPECT_EQ(table->signals[s].unit, expected.signals[s].unit);
    EXPECT_EQ(table->signals[s].variable, expected.signals[s].variable);
    EXPECT_EQ(table->signals[s].values, expected.signals[s].values);
  }
  ASSERT_EQ(table->texts.size(), 2u);
  EXPECT_EQ(table->texts[0].key, "supply_pressure");
  EXPECT_EQ(table->texts[0].text, "6.89 MPa");
  EXPECT_EQ(table->texts[1].text, "");
  EXPECT_EQ(warnings, (std::vector<std::string>{"before", "file: variable 'c' (a 1x2 cell array) not used"}));
}

TEST(IsolatedReader, TheReadersOwnErrorPassesThrough) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadIsolated(
      [](std::vector<std::string>*) -> Expected<SignalTable> { return UsageError("bad --unit"); }, 1000,
      "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(table.error().message, "bad --unit");
}

TEST(IsolatedReader, AChildThatDiesIsBadInput) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadIsolated(
      [](std::vector<std::string>*) -> Expected<SignalTable> {
        std::raise(SIGKILL);
        return SignalTable{};
      },
      1000, "file: cannot be read as MAT v7.3", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(table.error().message,
            "file: cannot be read as MAT v7.3: the HDF5 library failed on it (killed by signal 9, Killed)");
}

// A child that never answers is stopped at the wall-time limit (20 s for a small file).
TEST(IsolatedReader, AChildThatHangsIsStopped) {
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadIsolated(
      [](std::vector<std::string>*) -> Expected<SignalTable> {
        ::pause();
        return SignalTable{};
      },
      1000, "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().message, "file: cannot be read as HDF5: the HDF5 library failed on it (still reading after 20 s)");
}

// The address-space limit: 4 GiB plus 16 times the file. A sanitizer build has none (its
// shadow memory needs the address space), so there the allocation would succeed.
TEST(IsolatedReader, MemoryBeyondTheLimitIsBadInput) {
  if (kSanitized) GTEST_SKIP() << "no address-space limit under the sanitizers";
  std::vector<std::string> warnings;
  Expected<SignalTable> table = ReadIsolated(
      [](std::vector<std::string>*) -> Expected<SignalTable> {
        std::vector<double> huge(std::size_t{1} << 30);  // 8 GiB
        SignalTable out;
        out.signals.push_back({"x", "", "x", {huge[1]}});
        return out;
      },
      1 << 20, "file: cannot be read as HDF5", &warnings);
  ASSERT_FALSE(table.has_value());
  EXPECT_EQ(table.error().message,
            "file: cannot be read as HDF5: it needs more memory than the reader allows (4112 MiB)");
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

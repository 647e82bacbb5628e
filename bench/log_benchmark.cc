// Ingestion speed (the log-ingestion acceptance): a 1,000,000-row, 6-column rig recording must load in under 1 s.
// The file is written once into a temporary folder by FormatRecording, in rig units (ms, mm,
// bar, L/min, V, degC) with the digits a rig logger writes, so every cell goes through the
// number parser and a unit conversion.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/error.h"
#include "log/csv_reader.h"
#include "log/csv_writer.h"

namespace valvemap {
namespace {

constexpr std::size_t kRows = 1'000'000;

// The recording's text and a file holding it, made once for all benchmarks of this program.
class RecordingFixture {
 public:
  RecordingFixture() {
    std::vector<double> t(kRows), x(kRows), p1(kRows), p2(kRows), q(kRows), v(kRows);
    for (std::size_t i = 0; i < kRows; ++i) {
      const double time = static_cast<double>(i) * 1e-3;  // 1 kHz
      t[i] = time;
      const double sweep = std::sin(2.0 * std::numbers::pi * 0.2 * time);  // 0.2 Hz
      x[i] = 2e-3 * sweep;                                                 // +-2 mm
      p1[i] = 4.5e6 + 1e4 * std::sin(time);                                // ~45 bar
      p2[i] = 1e6 + 5e5 * std::cos(0.3 * time);                            // 5..15 bar
      q[i] = 3e-4 * sweep;                                                 // +-18 L/min
      v[i] = 5.0 * sweep;                                                  // +-5 V
    }
    text_ = FormatRecording({{"supply pressure", "650 psi"}}, {{"t", "ms", t, 9},
                                                               {"x", "mm", x, 6},
                                                               {"p1", "bar", p1, 6},
                                                               {"p2", "bar", p2, 6},
                                                               {"q", "L/min", q, 6},
                                                               {"v", "V", v, 5}});
    path_ = std::filesystem::temp_directory_path() / ("valvemap_log_benchmark_" + std::to_string(::getpid()) + ".csv");
    VALVEMAP_CHECK(WriteFileAtomically(path_.string(), text_).has_value());
  }
  ~RecordingFixture() { std::filesystem::remove(path_); }

  const std::string& text() const { return text_; }
  std::string path() const { return path_.string(); }

  static const RecordingFixture& Get() {
    static const RecordingFixture fixture;
    return fixture;
  }

 private:
  std::string text_;
  std::filesystem::path path_;
};

// The whole job: read the file from disk, parse, convert to SI, derive dp = p1 - p2.
void BM_ReadRecording_1M_Rows_6_Columns(benchmark::State& state) {
  const RecordingFixture& fixture = RecordingFixture::Get();
  for (auto _ : state) {
    std::vector<std::string> warnings;
    Expected<Recording> recording = ReadRecording(fixture.path(), {}, &warnings);
    VALVEMAP_CHECK(recording.has_value() && recording->rows == kRows);
    benchmark::DoNotOptimize(recording->columns.back().values.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fixture.text().size()));
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(kRows * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadRecording_1M_Rows_6_Columns)->Unit(benchmark::kMillisecond);

// Parsing alone, from text already in memory.
void BM_ParseRecording_1M_Rows_6_Columns(benchmark::State& state) {
  const RecordingFixture& fixture = RecordingFixture::Get();
  for (auto _ : state) {
    std::vector<std::string> warnings;
    Expected<Recording> recording = ParseRecording(fixture.text(), "bench.csv", {}, &warnings);
    VALVEMAP_CHECK(recording.has_value() && recording->rows == kRows);
    benchmark::DoNotOptimize(recording->columns.back().values.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fixture.text().size()));
}
BENCHMARK(BM_ParseRecording_1M_Rows_6_Columns)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace valvemap

BENCHMARK_MAIN();

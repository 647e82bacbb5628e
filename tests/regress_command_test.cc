// valvemap regress through RunRegress, with the real tools as child processes (the closed-loop and regression
// acceptance): THE perturbation test (a flow meter with a 5 % gain error fails the fit case, naming the case and the
// figure; the same recordings rewritten without the error pass), a bad manifest (exit 3, file:line:column), a failed
// step (its stderr in the message), --jobs and --shard giving the same results as one job, and --update writing the
// manifest so the next run passes.
#include "valvemap/regress_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "log/csv_reader.h"
#include "log/csv_writer.h"
#include "stream_capture.h"

namespace valvemap {
namespace {

namespace fs = std::filesystem;
using testing::CerrCapture;
using testing::ReadAll;

// The flow meter's gain error of the perturbation test (the closed-loop and regression acceptance: "a flow meter with 5
// % gain error").
constexpr double kMeterGainError = 1.05;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("valvemap_regress_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteText(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Copies every recording of data/<folder> into `to`/<folder> through lib/log (read to SI, written
// back in each column's own unit) with the flow column multiplied by `gain`.
void CopyRecordings(const std::string& folder, const fs::path& to, double gain) {
  const fs::path from = fs::path(VALVEMAP_SOURCE_DIR) / "data" / folder;
  fs::create_directories(to / folder);
  for (const auto& entry : fs::directory_iterator(from)) {
    if (entry.path().extension() != ".csv") continue;
    std::vector<std::string> warnings;
    Expected<Recording> recording = ReadRecording(entry.path().string(), {}, &warnings);
    ASSERT_TRUE(recording.has_value()) << recording.error().message;
    std::vector<std::pair<std::string, std::string>> metadata;
    for (const MetadataEntry& m : recording->metadata) metadata.emplace_back(m.raw_key, m.text);
    std::vector<OutputColumn> columns;
    for (const Column& column : recording->columns) {
      OutputColumn out{column.name, column.unit_text, column.values};
      if (column.role == Role::kFlow) {
        for (double& q : out.values) q *= gain;
      }
      columns.push_back(std::move(out));
    }
    ASSERT_TRUE(WriteRecording((to / folder / entry.path().filename()).string(), metadata, columns).has_value());
  }
}

RegressCommandOptions Options(const std::string& manifest) {
  RegressCommandOptions options;
  options.manifest_path = manifest;
  options.tools_dir = VALVEMAP_TOOLS_DIR;
  options.jobs = 2;
  return options;
}

TEST(RegressCommandTest, FlowMeterGainErrorFailsTheFitCaseNamingTheFigure) {
  const std::string manifest = std::string(VALVEMAP_SOURCE_DIR) + "/data/regress.toml";
  for (const double gain : {1.0, kMeterGainError}) {
    const fs::path data = TempDir(gain == 1.0 ? "unperturbed" : "perturbed");
    // The fit case runs the bundled pipeline (data/pipeline.toml): every folder it reads, the
    // static-flow tests (the map the case checks) through the meter with the gain error.
    CopyRecordings("sim-static", data, gain);
    for (const char* folder : {"sim-lowflow", "sim-lowflow-out", "sim-sinusoid", "sim-primary", "sim-main"}) {
      fs::copy(fs::path(VALVEMAP_SOURCE_DIR) / "data" / folder, data / folder, fs::copy_options::recursive);
    }
    RegressCommandOptions options = Options(manifest);
    options.cases = {"fit"};
    options.data_dir = data.string();
    std::ostringstream out;
    CerrCapture progress;
    const int code = RunRegress(options, out);
    if (gain == 1.0) {
      EXPECT_EQ(code, 0) << out.str();
      EXPECT_NE(progress.text().find("[1/1] fit pass"), std::string::npos) << progress.text();
    } else {
      EXPECT_EQ(code, 1) << out.str();
      // The gain error scales C1, C2, C4, C5 by 1.05 (within their wide standard errors) and
      // leaves the relative %RSRE alone; the rated flow and the orifice's Cd w move by 5 %.
      EXPECT_NE(out.str().find("FAILED case \"fit\": figure \"rated flow\": off by 5 % (allowed 2 %)"),
                std::string::npos)
          << out.str();
      EXPECT_NE(out.str().find("figure \"orifice Cd w\": off by 5 %"), std::string::npos) << out.str();
      EXPECT_NE(progress.text().find("[1/1] fit FAIL"), std::string::npos) << progress.text();
    }
  }
}

// Four quick cases (valvemap info on the small example recording) for the runner's mechanics.
std::string QuickManifest(double expected_mean_spool_m) {
  std::string text = "# quick cases\n";
  for (const char* name : {"a", "b", "c", "d"}) {
    text += std::string("[[case]]\nname = \"") + name +
            "\"\nsteps = [[\"valvemap\", \"info\", \"{data}/example/static_test.csv\", \"--json\", \">\", "
            "\"info.json\"]]\n"
            "  [[case.check]]\n  figure = \"mean spool\"\n  document = \"info.json\"\n"
            "  pointer = \"/files/0/columns/1/mean_si\"\n  unit = \"m\"\n  expected = " +
            std::to_string(expected_mean_spool_m) + "  # the example's spool: 1.4 .. 2.6 mm\n  rel = 0.01\n";
  }
  return text;
}

TEST(RegressCommandTest, JobsShardsAndUpdate) {
  const fs::path dir = TempDir("quick");
  const std::string manifest = (dir / "regress.toml").string();
  // The example's spool positions are 1.4 .. 2.6 mm by 0.2 mm, held equally long: mean 2 mm;
  // 3 mm is far outside 1 %.
  WriteText(manifest, QuickManifest(0.003));
  RegressCommandOptions options = Options(manifest);
  options.data_dir = std::string(VALVEMAP_SOURCE_DIR) + "/data";
  options.junit_path = (dir / "junit.xml").string();
  std::ostringstream one_job;
  std::ostringstream two_jobs;
  {
    CerrCapture progress;
    options.jobs = 1;
    EXPECT_EQ(RunRegress(options, one_job), 1);
    options.jobs = 2;
    EXPECT_EQ(RunRegress(options, two_jobs), 1);
  }
  EXPECT_EQ(one_job.str(), two_jobs.str());  // results in manifest order, whatever ran first
  EXPECT_NE(two_jobs.str().find("FAILED case \"a\": figure \"mean spool\": off by -33.3333 % (allowed 1 %)"),
            std::string::npos)
      << two_jobs.str();
  const std::string junit = ReadAll(options.junit_path);
  EXPECT_NE(junit.find("tests=\"4\" failures=\"4\""), std::string::npos) << junit;

  // The shards 0/3, 1/3, 2/3 together run every case once.
  options.junit_path.clear();
  options.output.json = true;
  std::vector<std::string> run;
  for (int i = 0; i < 3; ++i) {
    options.shard = std::to_string(i) + "/3";
    std::ostringstream out;
    CerrCapture progress;
    RunRegress(options, out);
    const nlohmann::json document = nlohmann::json::parse(out.str());
    for (const auto& c : document["cases"]) run.push_back(c["name"]);
  }
  std::sort(run.begin(), run.end());
  EXPECT_EQ(run, (std::vector<std::string>{"a", "b", "c", "d"}));

  // --update writes the measured mean in place of 0.003, keeps the comments, and then it passes.
  options.shard = "0/1";
  options.output.json = false;
  options.update = true;
  std::ostringstream diff;
  {
    CerrCapture progress;
    EXPECT_EQ(RunRegress(options, diff), 0);
  }
  EXPECT_NE(diff.str().find("4 expected value(s) updated"), std::string::npos) << diff.str();
  EXPECT_NE(diff.str().find("a / mean spool: 0.003 m -> 0.002 m (0.003 -> 0.00"), std::string::npos) << diff.str();
  const std::string updated = ReadAll(manifest);
  EXPECT_NE(updated.find("# the example's spool: 1.4 .. 2.6 mm"), std::string::npos);
  EXPECT_EQ(updated.find("0.003000"), std::string::npos) << updated;
  options.update = false;
  std::ostringstream after;
  CerrCapture progress;
  EXPECT_EQ(RunRegress(options, after), 0) << after.str();
}

TEST(RegressCommandTest, BadManifestIsExitThreeWithItsPlace) {
  const fs::path dir = TempDir("bad");
  const std::string manifest = (dir / "regress.toml").string();
  WriteText(manifest, "[[case]]\nname = \"x\"\nsteps = [[\"bash\", \"-c\", \"true\"]]\n");
  std::ostringstream out;
  CerrCapture errors;
  EXPECT_EQ(RunRegress(Options(manifest), out), 3);
  EXPECT_EQ(errors.text(),
            "valvemap regress: " + manifest + ":3:11: expected a tool (valvemap, sysid or valvesim), got \"bash\"\n");
  RegressCommandOptions options = Options(manifest);
  options.shard = "3/3";
  EXPECT_EQ(RunRegress(options, out), 3);  // the manifest is read first
}

TEST(RegressCommandTest, FailedStepReportsItsStderr) {
  const fs::path dir = TempDir("step");
  const std::string manifest = (dir / "regress.toml").string();
  WriteText(
      manifest,
      "[[case]]\nname = \"broken\"\nsteps = [[\"valvemap\", \"fit\", \"{data}/missing.csv\", \"-o\", \"m.json\"]]\n"
      "[[case.check]]\nfigure = \"C1\"\ndocument = \"m.json\"\npointer = \"/coefficients/C1\"\nunit = \"1\"\n"
      "expected = 1\nrel = 0.1\n");
  std::ostringstream out;
  CerrCapture progress;
  EXPECT_EQ(RunRegress(Options(manifest), out), 1);
  EXPECT_NE(out.str().find("FAILED case \"broken\": step 1 (valvemap fit) failed with exit code 3: valvemap fit: "
                           "cannot open " +
                           (dir / "missing.csv").string()),
            std::string::npos)
      << out.str();
}

}  // namespace
}  // namespace valvemap

// valvesim mrc-step and lffc through the tool's dispatch (the closed-loop and regression acceptance): the JSON fields
// CI reads, determinism, the PNG and CSV outputs, and exit codes for bad input and bad usage.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "common/cli.h"
#include "export/export_artifacts.h"
#include "proof/test/loop_fixture.h"
#include "stream_capture.h"
#include "tool_run.h"
#include "valvesim/commands.h"

namespace valvemap {
namespace {

cli::Tool Valvesim() {
  return {"valvesim", "test", {SetupMrcStepCommand, SetupLffcCommand, SetupScoreLffcCommand, SetupScoreStepCommand}};
}

int RunValvesim(std::vector<std::string> args, std::string* printed) {
  return testing::RunToolOn(Valvesim(), std::move(args), printed);
}

class ClosedLoopCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ::setenv("SOURCE_DATE_EPOCH", "0", 1);  // provenance date fixed: outputs comparable byte for byte
    documents_ = proof::testing::WriteLoopDocuments(dir_, proof::testing::ExactMap(proof::testing::ExactMapRig()),
                                                    proof::testing::ThesisCornerDesign());
  }
  std::vector<std::string> Documents() const {
    return {"--model",      documents_.model_path,     "--zone", documents_.zone_path,
            "--controller", documents_.controller_path};
  }
  std::vector<std::string> Lffc(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"lffc"};
    for (const std::string& a : Documents()) args.push_back(a);
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  proof::testing::ScratchDir dir_{"valvemap_closed_loop_command_test"};
  proof::LoopDocuments documents_;
};

// The fields a CI check reads (the closed-loop and regression acceptance): cases[] with name, mean_rsre_pct, in_zone,
// and thesis_pct exactly where the thesis prints one.
TEST_F(ClosedLoopCommand, LffcJsonFields) {
  std::string printed;
  ASSERT_EQ(RunValvesim(Lffc({"--case", "const+0.3_6.21MPa", "--case", "sine0.3Hz_5.17MPa", "--json"}), &printed), 0);
  const nlohmann::json d = nlohmann::json::parse(printed);
  EXPECT_EQ(d["schema"], "valvemap/lffc/1");
  ASSERT_EQ(d["cases"].size(), 2u);
  for (const auto& c : d["cases"]) {
    EXPECT_TRUE(c["name"].is_string());
    EXPECT_TRUE(c["mean_rsre_pct"].is_number());
    EXPECT_TRUE(c["in_zone"].is_boolean());
  }
  EXPECT_EQ(d["cases"][0]["name"], "const+0.3_6.21MPa");
  EXPECT_FALSE(d["cases"][0].contains("thesis_pct"));
  EXPECT_EQ(d["cases"][1]["thesis_pct"], 8.40);  // thesis Sec. 5.5.2, 0.3 Hz
  EXPECT_TRUE(d["cases"][1]["drift_deg"].is_number());
  EXPECT_TRUE(d["cases"][1]["tip_error_m"].is_number());
}

// Same inputs and seed, same bytes; -o writes what --json prints; --plot and --csv one file per case.
TEST_F(ClosedLoopCommand, LffcDeterministicAndWritesItsFiles) {
  std::string first, second, table;
  const std::string json_path = dir_.Path("lffc.json");
  ASSERT_EQ(RunValvesim(Lffc({"--case", "const-0.3_4.83MPa", "--json"}), &first), 0);
  ASSERT_EQ(RunValvesim(Lffc({"--case", "const-0.3_4.83MPa", "--json"}), &second), 0);
  EXPECT_EQ(first, second);
  ASSERT_EQ(RunValvesim(Lffc({"--case", "const-0.3_4.83MPa", "-o", json_path, "--plot", dir_.Path("png"), "--csv",
                              dir_.Path("csv")}),
                        &table),
            0);
  EXPECT_EQ(testing::ReadAll(json_path), first);
  EXPECT_NE(table.find("const-0.3_4.83MPa"), std::string::npos) << table;
  EXPECT_NE(table.find("[%RSRE]"), std::string::npos) << table;
  EXPECT_TRUE(std::filesystem::exists(dir_.Path("png/lffc_const-0.3_4.83MPa.png")));
  EXPECT_TRUE(std::filesystem::exists(dir_.Path("csv/lffc_const-0.3_4.83MPa.csv")));
}

// --header runs what the header holds: the same cases as the documents it was exported from.
TEST_F(ClosedLoopCommand, HeaderGivesTheSameRunAsItsDocuments) {
  ExportOptions options;
  options.model_path = documents_.model_path;
  options.zone_path = documents_.zone_path;
  options.controller_path = documents_.controller_path;
  Expected<ExportResult> exported = ExportController(options);
  ASSERT_TRUE(exported.has_value()) << exported.error().message;
  const std::string header = dir_.Write("valve_params.h", exported->header);
  std::string from_documents, from_header;
  ASSERT_EQ(RunValvesim(Lffc({"--case", "const+0.2_4.83MPa", "--json"}), &from_documents), 0);
  ASSERT_EQ(RunValvesim({"lffc", "--header", header, "--case", "const+0.2_4.83MPa", "--json"}, &from_header), 0);
  EXPECT_EQ(nlohmann::json::parse(from_header)["cases"], nlohmann::json::parse(from_documents)["cases"]);
  std::string printed;
  testing::CerrCapture cerr;
  EXPECT_EQ(RunValvesim({"lffc", "--header", header, "--model", documents_.model_path}, &printed), 2);
}

TEST_F(ClosedLoopCommand, MrcStepJsonFields) {
  std::string printed;
  ASSERT_EQ(RunValvesim({"mrc-step", "--model", documents_.model_path, "--controller", documents_.controller_path,
                         "--steps-mm", "1", "--supply-MPa", "3.45,6.89", "--duration-s", "1", "--json"},
                        &printed),
            0);
  const nlohmann::json d = nlohmann::json::parse(printed);
  EXPECT_EQ(d["schema"], "valvemap/mrc-step/1");
  ASSERT_EQ(d["cases"].size(), 2u);
  for (const char* field : {"rise_time_s", "overshoot_pct", "steady_state_error_pct", "settling_time_s"}) {
    EXPECT_TRUE(d["cases"][0][field].is_number()) << field;
  }
  EXPECT_EQ(d["rise_time_spread_s"].size(), 1u);
}

// A malformed document is bad input (exit 3) with file:line:column, so is a missing data/ in the
// no-argument mode; a missing document or an unknown case is a usage error (exit 2).
TEST_F(ClosedLoopCommand, BadInputAndUsage) {
  const std::string broken = dir_.Write("broken.json", "{\n  \"schema\": \"valvemap/orifice-model/1\",\n  oops\n}\n");
  std::string printed;
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"lffc", "--model", broken, "--controller", documents_.controller_path}, &printed), 3);
    EXPECT_NE(cerr.text().find(broken + ":3:"), std::string::npos) << cerr.text();
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"mrc-step", "--model", documents_.model_path, "--controller", broken}, &printed), 3);
  }
  {
    // --drift: the update's settings are checked before anything runs; the exact map lacks the
    // terms the update scales (C1 = C2 = C5 = 0), which is bad input.
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim(Lffc({"--drift", "--adapt-bound", "15"}), &printed), 2);
    EXPECT_EQ(cerr.text(), "valvesim lffc: --adapt-bound: expected a fraction in (0, 1), e.g. 20%\n");
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim(Lffc({"--drift"}), &printed), 3);
    EXPECT_EQ(cerr.text(),
              "valvesim lffc: the online map update cannot start from the controller's maps (it needs C1, C2, C4, "
              "C5 nonzero, a domain with dP_min > 0 and Q_max > 0, and the flow rising with the opening)\n");
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"mrc-step", "--model", documents_.model_path}, &printed), 2);
    EXPECT_NE(cerr.text().find("--controller"), std::string::npos) << cerr.text();
  }
  {
    // No documents: the bundled pipeline, which needs the recordings.
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"lffc", "--data", dir_.Path("no-data"), "--work", dir_.Path("work")}, &printed), 3);
    EXPECT_NE(cerr.text().find(": step 1 (valvemap fit): no file matches \"" + dir_.Path("no-data") +
                               "/sim-static/static-flow_x1.[4-9]*.csv\""),
              std::string::npos)
        << cerr.text();
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim(Lffc({"--case", "no-such-case"}), &printed), 2);
    EXPECT_NE(cerr.text().find("const+0.1_4.14MPa"), std::string::npos) << cerr.text();
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"mrc-step", "--model", documents_.model_path, "--controller", documents_.controller_path,
                           "--steps-mm", "5"},
                          &printed),
              2);
  }
}

// The recorded run scored again (valvesim score-lffc on the --csv records, no flags) gives the
// very figures the live run printed, bit for bit: one scoring function, and the columns it reads
// written round-trip exact. With preview (the default) and without it.
TEST_F(ClosedLoopCommand, ScoreLffcReproducesTheLiveFiguresExactly) {
  for (const bool preview : {true, false}) {
    std::vector<std::string> args = {"--case",
                                     "const-0.2_4.14MPa",
                                     "--case",
                                     "sine0.2Hz_5.17MPa",
                                     "--json",
                                     "--csv",
                                     dir_.Path(preview ? "with" : "without")};
    if (!preview) args.push_back("--no-preview");
    std::string live_text, scored_text;
    ASSERT_EQ(RunValvesim(Lffc(args), &live_text), 0);
    const nlohmann::json live = nlohmann::json::parse(live_text);
    const std::string folder = dir_.Path(preview ? "with" : "without");
    ASSERT_EQ(RunValvesim({"score-lffc", folder + "/lffc_const-0.2_4.14MPa.csv", folder + "/lffc_sine0.2Hz_5.17MPa.csv",
                           "--json"},
                          &scored_text),
              0);
    const nlohmann::json scored = nlohmann::json::parse(scored_text);
    EXPECT_EQ(scored["schema"], "valvemap/score-lffc/1");
    ASSERT_EQ(scored["runs"].size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const nlohmann::json& a = live["cases"][i];
      const nlohmann::json& b = scored["runs"][i];
      for (const char* field : {"mean_rsre_pct", "max_rsre_pct", "evaluated_s", "in_zone_fraction", "in_zone"}) {
        EXPECT_EQ(b[field], a[field]) << a["name"] << " " << field;
      }
      EXPECT_GT(b["mean_rsre_pct"].get<double>(), 0.0);
    }
    // Drift and tip error are printed for the sinusoids only.
    EXPECT_EQ(scored["runs"][1]["drift_deg"], live["cases"][1]["drift_deg"]);
    EXPECT_EQ(scored["runs"][1]["tip_error_m"], live["cases"][1]["tip_error_m"]);
    EXPECT_EQ(live["cases"][1]["preview_s"].get<double>() > 0.0, preview);
  }
}

// score-step on the mrc-step --csv records: the live run's rise time, overshoot, steady-state
// error and settling time, bit for bit.
TEST_F(ClosedLoopCommand, ScoreStepReproducesTheLiveFiguresExactly) {
  std::string live_text, scored_text;
  ASSERT_EQ(RunValvesim(
                {"mrc-step", "--model", documents_.model_path, "--controller", documents_.controller_path, "--steps-mm",
                 "1.5", "--supply-MPa", "5.17", "--duration-s", "1", "--json", "--csv", dir_.Path("steps")},
                &live_text),
            0);
  const nlohmann::json live = nlohmann::json::parse(live_text)["cases"][0];
  ASSERT_EQ(RunValvesim({"score-step", dir_.Path("steps/mrc_step_1.50mm@5.17MPa.csv"), "--json"}, &scored_text), 0);
  const nlohmann::json scored = nlohmann::json::parse(scored_text)["runs"][0];
  for (const char* field :
       {"rise_time_s", "rose", "overshoot_pct", "steady_state_error_pct", "settling_time_s", "step_m"}) {
    EXPECT_EQ(scored[field], live[field]) << field;
  }
  EXPECT_TRUE(scored["rose"].get<bool>());
  EXPECT_EQ(scored["step_time_s"], 0.1);  // the command steps at 0.1 s (MrcStepOptions)
}

// A log without the desired angle or the spool command: bad input (exit 3), the reader's exact text.
TEST_F(ClosedLoopCommand, ScoreCommandsNameAMissingColumn) {
  const std::string log = dir_.Write("run.csv", "t [s],theta [deg],x [mm]\n0,1,0.5\n0.001,1.1,0.6\n");
  std::string printed;
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"score-lffc", log}, &printed), 3);
    EXPECT_EQ(cerr.text(), "valvesim score-lffc: " + log +
                               ": missing column for role 'theta_d' (needed: t, theta, theta_d; headers found: "
                               "\"t [s]\", \"theta [deg]\", \"x [mm]\")\n");
  }
  {
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"score-step", log}, &printed), 3);
    EXPECT_EQ(cerr.text(), "valvesim score-step: " + log +
                               ": missing column for role 'x_cmd' (needed: t, x_cmd, x; headers found: "
                               "\"t [s]\", \"theta [deg]\", \"x [mm]\")\n");
  }
  {
    // --column gives another log's header the role; two rows are too short for the 0.2 s filter.
    const std::string other = dir_.Write("other.csv", "t [s],theta [deg],demand [deg]\n0,1,1\n0.001,1.1,1.2\n");
    testing::CerrCapture cerr;
    EXPECT_EQ(RunValvesim({"score-lffc", other, "--column", "theta_d=demand"}, &printed), 3);
    EXPECT_EQ(cerr.text(), "valvesim score-lffc: " + other +
                               ": expected at least 0.2 s of samples (the velocity filter's window), got 2 rows\n");
  }
}

}  // namespace
}  // namespace valvemap

// valvemap datasheet on valvesim's valve tests (flow-triangle, pressure-gain, internal-leakage,
// written as CSV and read back through ingestion), against the simulator's parameters: the
// hysteresis, overlap and leakage the rig was built with, and the analytic orifice flow at the
// rated command. Then the command's errors, pinned.
#include "valvemap/datasheet_command.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/procedures.h"
#include "stream_capture.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// The datasheet acceptance: hysteresis, overlap and leakage within 10 % of the rig's.
constexpr double kAcceptance = 0.10;
// Rated flow against the orifice law: the meter's 0.5 % noise, and the spool's approach at the
// settled median (under 8 % of one 80 um step left of 1.46 mm of full-edge opening: 0.4 %).
constexpr double kRatedFlowTolerance = 0.01;
// The primary stage's loop (0.04 V) from dp_pilot: 7 kPa pressure noise over about 60 steps of
// 29 samples leaves a 4 % standard error (noise-free, the estimate is exact to 6 digits); 15 %
// is over 3 of them.
constexpr double kPilotTolerance = 0.15;

std::filesystem::path Folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("valvemap_datasheet_" + name);
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::string Write(const Expected<std::vector<sim::SimulatedRun>>& runs, const std::filesystem::path& folder) {
  EXPECT_TRUE(runs.has_value());
  const Expected<std::vector<std::string>> paths = sim::WriteRuns(*runs, folder.string());
  EXPECT_TRUE(paths.has_value());
  return paths->front();
}

// The three valve tests on the default rig, recorded once for the suite.
const std::vector<std::string>& SimulatedTests() {
  static const std::vector<std::string> paths = [] {
    const sim::SimulationSetup setup;
    const std::filesystem::path folder = Folder("sim");
    return std::vector<std::string>{Write(sim::SimulateFlowTriangle(setup, {}), folder),
                                    Write(sim::SimulatePressureGain(setup, {}), folder),
                                    Write(sim::SimulateInternalLeakage(setup, {}), folder)};
  }();
  return paths;
}

nlohmann::json RunJson(DatasheetCommandOptions options) {
  options.output.json = true;
  std::ostringstream out;
  EXPECT_EQ(RunDatasheet(options, out), 0);
  return nlohmann::json::parse(out.str());
}

TEST(DatasheetCommandTest, RecoversTheSimulatorsHysteresisOverlapAndLeakage) {
  const sim::Rig rig = sim::DefaultRig();
  const sim::ValveTestConditions conditions;
  const double drop = conditions.valve_drop_Pa;
  const double supply = rig.supply.tank_pressure_Pa + drop;  // held by the procedures' regulator
  DatasheetCommandOptions options;
  options.runs = SimulatedTests();
  const nlohmann::json doc = RunJson(options);

  // Hysteresis in command: the primary stage's play (2 h) plus the spool's sliding friction
  // (2 F_c) over the pilot force per volt A_p K_p(ps) (eq 2.17, K_T = 1 at 38 degC; valve_stages.h).
  const double force_per_V = rig.main_stage.pilot_area_m2 *
                             (rig.primary_stage.gain_slope_per_V * supply + rig.primary_stage.gain_offset_Pa_per_V);
  const double hysteresis_V =
      2.0 * rig.primary_stage.hysteresis_half_width_V + 2.0 * rig.main_stage.coulomb_N / force_per_V;
  EXPECT_TRUE(IsNearRelative(doc["flow"]["hysteresis_V"], hysteresis_V, kAcceptance, "hysteresis [V]"));
  // The primary stage alone (dp_pilot): the play, 2 h.
  EXPECT_TRUE(IsNearRelative(doc["flow"]["pilot_hysteresis_V"], 2.0 * rig.primary_stage.hysteresis_half_width_V,
                             kPilotTolerance, "primary-stage hysteresis [V]"));

  // Overlap per edge, in spool and in command (the static spool gain A_p K_p / k).
  const double overlap = rig.metering_edge.overlap_m;
  EXPECT_TRUE(IsNearRelative(doc["pressure_gain"]["overlap_m"], overlap, kAcceptance, "overlap [m]"));
  EXPECT_TRUE(IsNearRelative(doc["pressure_gain"]["overlap_V"], overlap * rig.main_stage.spring_N_per_m / force_per_V,
                             kAcceptance, "overlap [V]"));

  // Internal leakage at null: P->A and P->B each through an annulus of length `overlap` at half
  // the drop, Q = 2 pi D c^3 (drop / 2) / (12 mu overlap) (spool_flow_law.h), mu at 38 degC.
  const double viscosity =
      rig.fluid.viscosity_m2_per_s * std::exp(-rig.fluid.viscosity_slope_per_degC *
                                              (conditions.temperature_degC - rig.fluid.reference_temperature_degC));
  const double c = rig.metering_edge.radial_clearance_m;
  const double leakage = std::numbers::pi * rig.metering_edge.spool_diameter_m * c * c * c * drop /
                         (12.0 * rig.fluid.density_kg_per_m3 * viscosity * overlap);
  EXPECT_TRUE(IsNearRelative(doc["leakage"]["null_leakage_m3_per_s"], leakage, kAcceptance, "leakage [m^3/s]"));

  // Threshold at a reversal: the play, then from sliding (+F_c) to break-away (-F_s).
  const double threshold_V = 2.0 * rig.primary_stage.hysteresis_half_width_V +
                             (rig.main_stage.coulomb_N + rig.main_stage.stiction_N) / force_per_V;
  EXPECT_TRUE(IsNearRelative(doc["threshold"]["threshold_V"], threshold_V, kAcceptance, "threshold [V]"));

  // Rated flow: at +0.2 V the spool slides to x = (A_p K_p (V - h) - F_c) / k; two edges in
  // series take half the drop each: Q = Cd (w_n (notch_end - overlap) + w_f (x - notch_end))
  // sqrt(2 (drop / 2) / rho) (eq 3.2; the flow number is far above critical, Cd = Cd_inf).
  const sim::MeteringEdgeParameters& e = rig.metering_edge;
  const double rated_V = sim::FlowTriangleOptions{}.triangle.peak_V;
  const double x = (force_per_V * (rated_V - rig.primary_stage.hysteresis_half_width_V) - rig.main_stage.coulomb_N) /
                   rig.main_stage.spring_N_per_m;
  const double area =
      e.notch_area_gradient_m * (e.notch_end_m - e.overlap_m) + e.full_area_gradient_m * (x - e.notch_end_m);
  // Besides the orifice, the clearance leaks along the open edge's shortest seal and back along
  // the covered A->T edge (0.37 % of the flow here).
  const double annulus =
      std::numbers::pi * e.spool_diameter_m * c * c * c * 0.5 * drop / (12.0 * rig.fluid.density_kg_per_m3 * viscosity);
  const double orifice = e.discharge_coefficient * area * std::sqrt(drop / rig.fluid.density_kg_per_m3) +
                         annulus / e.min_seal_length_m - annulus / (e.overlap_m + x);
  EXPECT_TRUE(IsNearRelative(doc["flow"]["rated_flow_m3_per_s"], orifice, kRatedFlowTolerance, "rated flow [m^3/s]"));
  EXPECT_TRUE(IsNearRelative(doc["flow"]["rated_flow_negative_m3_per_s"], orifice, kRatedFlowTolerance,
                             "rated flow, negative [m^3/s]"));
  // The flow edge: where the full-edge line meets zero flow, notch_end less the notches' flow
  // over the full edge's gradient.
  EXPECT_TRUE(
      IsNearRelative(doc["flow"]["flow_edge_spool_m"],
                     e.notch_end_m - e.notch_area_gradient_m * (e.notch_end_m - e.overlap_m) / e.full_area_gradient_m,
                     kAcceptance, "flow edge [m]"));
}

TEST(DatasheetCommandTest, CarriesTheFrequencyFiguresOfAnFrfDocument) {
  const std::filesystem::path folder = Folder("frf");
  const std::string frf = (folder / "frf.json").string();
  std::ofstream(frf) << R"({"schema": "valvemap/frf/1", "bandwidth_3db_hz": 0.0325, "phase_90_hz": 0.41})";
  DatasheetCommandOptions options;
  options.runs = {SimulatedTests().front()};
  options.frf_path = frf;
  const nlohmann::json doc = RunJson(options);
  EXPECT_EQ(doc["frequency_response"]["bandwidth_3db_hz"], 0.0325);
  EXPECT_EQ(doc["frequency_response"]["phase_90_hz"], 0.41);
  EXPECT_EQ(doc["schema"], "valvemap/datasheet/1");
}

// Runs the command on `runs` (and `frf`), returns its exit code and stderr.
std::pair<int, std::string> Fails(const std::vector<std::string>& runs, const std::string& frf = "") {
  DatasheetCommandOptions options;
  options.runs = runs;
  options.frf_path = frf;
  testing::CerrCapture cerr;
  std::ostringstream out;
  const int code = RunDatasheet(options, out);
  return {code, cerr.text()};
}

TEST(DatasheetCommandTest, ErrorsNameTheFileAndWhatWasExpected) {
  const std::filesystem::path folder = Folder("bad");
  const std::string unnamed = (folder / "unnamed.csv").string();
  std::ofstream(unnamed) << "t [s],v [V],q [L/min]\n0,0,0\n1,0,0\n2,0,0\n";
  EXPECT_EQ(Fails({unnamed}), std::make_pair(3, "valvemap datasheet: " + unnamed +
                                                    ": expected a '# procedure: flow-triangle', 'pressure-gain' or "
                                                    "'internal-leakage' line naming the valve test\n"));

  const std::string ramp = (folder / "ramp.csv").string();
  std::ofstream(ramp) << "# procedure: flow-triangle\nt [s],v [V],x [mm],q [L/min],ps [MPa],pt [MPa]\n"
                         "0,0,0,0,7.1,0.1\n1,0,0,0,7.1,0.1\n2,0,0,0,7.1,0.1\n3,0.1,0,0,7.1,0.1\n4,0.2,0,0,7.1,0.1\n";
  EXPECT_EQ(Fails({ramp}), std::make_pair(3, "valvemap datasheet: " + ramp +
                                                 ":6:3: expected a command staircase, each step held for at least 3 "
                                                 "samples, got 1 at v = 0.1 V\n"));

  const std::string frf = (folder / "frf.json").string();
  std::ofstream(frf) << "{\"schema\": \"valvemap/frf/1\",\n \"bandwidth_3db_hz\": 0.03\n";
  const auto [code, message] = Fails({SimulatedTests().front()}, frf);
  EXPECT_EQ(code, 3);
  EXPECT_EQ(message.rfind("valvemap datasheet: " + frf + ":3:1: ", 0), 0u) << message;

  std::ofstream(frf, std::ios::trunc) << R"({"schema": "valvemap/frf/1", "bandwidth_3db_hz": 0.03})";
  EXPECT_EQ(Fails({SimulatedTests().front()}, frf),
            std::make_pair(3, "valvemap datasheet: " + frf + ": expected a positive number in \"phase_90_hz\"\n"));
}

}  // namespace
}  // namespace valvemap

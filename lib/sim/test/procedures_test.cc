#include "sim/procedures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "log/csv_reader.h"
#include "sim/spool_flow_law.h"
#include "tolerance.h"

namespace valvemap::sim {
namespace {

using testing::IsNearRelative;

// Short versions of every procedure (the full defaults take seconds each).
std::vector<std::pair<std::string, std::function<Expected<std::vector<SimulatedRun>>(const SimulationSetup&)>>>
ShortProcedures() {
  return {
      {"static-flow",
       [](const SimulationSetup& s) {
         StaticFlowOptions o;
         o.spool_m = {1.6e-3};
         o.load_Pa = {1e6, 3e6};
         o.step_duration_s = 10.0;
         return SimulateStaticFlow(s, o);
       }},
      {"low-flow",
       [](const SimulationSetup& s) {
         LowFlowOptions o;
         o.spool_m = {1.6e-3};
         o.supply_Pa = {4.13e6};
         o.max_duration_s = 2.0;
         return SimulateLowFlow(s, o);
       }},
      {"primary-static",
       [](const SimulationSetup& s) {
         PrimaryStaticOptions o;
         o.supply_Pa = {5.17e6};
         o.repeats = 1;
         o.step_duration_s = 1.0;
         return SimulatePrimaryStatic(s, o);
       }},
      {"primary-step", [](const SimulationSetup& s) { return SimulatePrimaryStep(s, PrimaryStepOptions{}); }},
      {"primary-ramp",
       [](const SimulationSetup& s) {
         PrimaryRampOptions o;
         o.ramp_rate_V_per_s = 5.0;
         return SimulatePrimaryRamp(s, o);
       }},
      {"main-step",
       [](const SimulationSetup& s) {
         MainStepOptions o;
         o.duration_s = 5.0;
         return SimulateMainStep(s, o);
       }},
      {"sinusoid",
       [](const SimulationSetup& s) {
         SinusoidOptions o;
         o.frequency_Hz = {0.2};
         o.supply_Pa = {5.52e6};
         o.duration_s = 3.0;
         return SimulateSinusoid(s, o);
       }},
      {"freq-response",
       [](const SimulationSetup& s) {
         FreqResponseOptions o;
         o.signals = {"chirp", "multisine"};
         o.amplitude_pct = {25.0};
         o.duration_s = 2.0;
         return SimulateFreqResponse(s, o);
       }},
  };
}

// Checked: every procedure writes logs that ingestion reads with no --column/--unit flags.
TEST(Procedures, EveryProcedureIsReadByIngestionWithoutOverrides) {
  const std::filesystem::path directory = std::filesystem::temp_directory_path() / "valvemap_sim_procedures_test";
  std::filesystem::remove_all(directory);
  for (const auto& [name, simulate] : ShortProcedures()) {
    const Expected<std::vector<SimulatedRun>> runs = simulate(SimulationSetup{});
    ASSERT_TRUE(runs.has_value()) << name;
    const Expected<std::vector<std::string>> paths = WriteRuns(*runs, directory.string());
    ASSERT_TRUE(paths.has_value()) << name;
    for (std::size_t i = 0; i < paths->size(); ++i) {
      std::vector<std::string> warnings;
      const Expected<Recording> recording = ReadRecording((*paths)[i], ReadOptions{}, &warnings);
      ASSERT_TRUE(recording.has_value()) << recording.error().message;
      EXPECT_TRUE(warnings.empty()) << (*paths)[i] << ": " << warnings.front();
      for (const Role role : {Role::kTime, Role::kVoltage, Role::kSpool, Role::kSupply, Role::kTemperature}) {
        EXPECT_TRUE(recording->Has(role)) << (*paths)[i] << " lacks " << ToString(role);
      }
      const bool ports = recording->FindMetadata("dp_pilot") == nullptr;
      for (const Role role : {Role::kPressureDrop, Role::kFlow, Role::kPressureA, Role::kPressureB, Role::kTank}) {
        EXPECT_EQ(recording->Has(role), ports) << (*paths)[i] << " role " << ToString(role);
      }
      EXPECT_EQ(recording->Has(Role::kAngle), name == "low-flow" || name == "sinusoid");
      EXPECT_EQ(recording->Has(Role::kSpoolCommand), name == "freq-response");
      EXPECT_EQ(recording->MetadataValue("seed"), 1.0);
      // Values in SI survive the round trip to the printed digits (7 significant).
      const auto x = recording->Values(Role::kSpool);
      const std::vector<double>& written = (*runs)[i].Values("x");
      ASSERT_EQ(x.size(), written.size());
      constexpr double kPrintedDigits = 1e-6;
      for (std::size_t k = 0; k < x.size(); k += 97) {
        if (written[k] != 0.0) {
          EXPECT_TRUE(IsNearRelative(x[k], written[k], kPrintedDigits, "x [m]"));
        }
      }
    }
  }
  std::filesystem::remove_all(directory);
}

// Checked: a run with the same seed is byte-identical; another seed changes the noise.
TEST(Procedures, SameSeedGivesByteIdenticalFiles) {
  const auto format = [](std::uint64_t seed) {
    SimulationSetup setup;
    setup.seed = seed;
    std::string text;
    for (const auto& [name, simulate] : ShortProcedures()) {
      const Expected<std::vector<SimulatedRun>> runs = simulate(setup);
      for (const SimulatedRun& run : *runs) text += FormatRecording(run.metadata, run.columns);
    }
    return text;
  };
  const std::string first = format(11);
  EXPECT_EQ(first, format(11));
  EXPECT_NE(first, format(12));
}

// The valve tests' staircase: 0 -> +peak -> -peak -> 0 in whole steps, each held hold_s.
TEST(Procedures, CommandTriangleClimbsFallsAndReturnsInHeldSteps) {
  const CommandTriangle triangle{0.2, 0.005, 15.0};
  EXPECT_EQ(triangle.steps_per_peak(), 40);
  EXPECT_DOUBLE_EQ(triangle.duration_s(), 161 * 15.0);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(14.9), 0.0);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(15.0), 0.005);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(40 * 15.0), 0.2);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(41 * 15.0), 0.195);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(120 * 15.0), -0.2);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(121 * 15.0), -0.195);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(160 * 15.0), 0.0);
  EXPECT_DOUBLE_EQ(triangle.CommandAt(1e6), 0.0);
  PressureGainOptions bad;
  bad.triangle.step_V = 0.0;
  EXPECT_EQ(SimulatePressureGain(SimulationSetup{}, bad).error().message,
            "pressure-gain: need 0 < step <= peak voltage");
}

// The valve tests hold ps - pt at the valve drop whatever the valve draws (the regulated supply),
// and ingestion finds the roles the datasheet needs.
TEST(Procedures, ValveTestsHoldTheValveDrop) {
  FlowTriangleOptions o;
  o.triangle = {0.2, 0.1, 10.0};  // 0, 0.1, 0.2, ... V: the full flow within 10 s steps
  const Expected<std::vector<SimulatedRun>> runs = SimulateFlowTriangle(SimulationSetup{}, o);
  ASSERT_TRUE(runs.has_value());
  const SimulatedRun& run = runs->front();
  const std::vector<double>& q = run.Values("q_true");
  const std::vector<double>& t = run.Values("t");
  std::vector<std::string> warnings;
  const Expected<Recording> recording =
      ParseRecording(FormatRecording(run.metadata, run.columns), "flow.csv", ReadOptions{}, &warnings);
  ASSERT_TRUE(recording.has_value());
  for (const Role role :
       {Role::kVoltage, Role::kSpool, Role::kFlow, Role::kSupply, Role::kTank, Role::kPressureA, Role::kPressureB}) {
    EXPECT_TRUE(recording->Has(role)) << ToString(role);
  }
  // At the end of the +0.2 V step (t = 29.5 s) the valve draws over 20 L/min; the supply,
  // unregulated, would fall by the relief's override times that (0.15 MPa).
  const std::size_t end_of_peak = static_cast<std::size_t>(29.5 * o.conditions.sample_rate_Hz);
  ASSERT_NEAR(t[end_of_peak], 29.5, 1e-9);
  EXPECT_GT(q[end_of_peak], 20.0 / 60000.0);
  const auto ps = recording->Values(Role::kSupply), pt = recording->Values(Role::kTank);
  // The transducers' 7 kPa noise (each), 10 kPa mains common to both.
  constexpr double kDropTolerance_Pa = 50e3;
  EXPECT_NEAR(ps[end_of_peak] - pt[end_of_peak], o.conditions.valve_drop_Pa, kDropTolerance_Pa);
}

}  // namespace
}  // namespace valvemap::sim

namespace valvemap::sim {
namespace {

// Checked: a retraction run lowers the arm with the spool negative and its q_valve_true is
// the A->T edge's flow (spool_flow_law.h Edge at s = -x, dP = p1 - pt), positive; the meter at
// the cap port reads the same flow with the opposite sign once the arm moves steadily; the
// extension run's is the P->A edge's. Both edges' flows are recomputed from the recorded truth
// columns with the same law, so they agree to rounding.
TEST(Procedures, LowFlowRecordsBothEdgesWithTheirOwnTruth) {
  LowFlowOptions o;
  o.spool_m = {1.8e-3};
  o.supply_Pa = {4.13e6};
  o.max_duration_s = 3.0;
  const Rig rig = DefaultRig();
  const Expected<std::vector<SimulatedRun>> runs = SimulateLowFlow(SimulationSetup{}, o);
  ASSERT_TRUE(runs.has_value());
  ASSERT_EQ(runs->size(), 2u);
  EXPECT_EQ((*runs)[0].name, "low-flow_x1.8mm_ps4.13MPa");
  EXPECT_EQ((*runs)[1].name, "low-flow-out_x1.8mm_ps4.13MPa");
  SpoolFlowLaw law(rig.metering_edge, rig.fluid);
  law.SetTemperature(o.temperature_degC);
  constexpr double kSameLaw = 1e-12;  // the same expression evaluated on the same doubles
  const double tank = rig.supply.tank_pressure_Pa;
  for (const SimulatedRun& run : *runs) {
    const bool out = run.name.starts_with("low-flow-out");
    const auto& x = run.Values("x_true");
    const auto& dp = run.Values("dp_true");  // ps - p1 at x > 0
    const auto& p1 = run.Values("p1_true");
    const auto& q_edge = run.Values("q_valve_true");
    const auto& q_meter = run.Values("q_true");
    const auto& theta = run.Values("theta");
    ASSERT_GT(x.size(), 20u);
    const std::size_t i = x.size() / 2;  // mid-run: the spool held, the arm moving
    EXPECT_TRUE(out ? x[i] < -1.7e-3 : x[i] > 1.7e-3) << run.name;
    const double truth = out ? law.Edge(-x[i], p1[i] - tank).q_m3_per_s : law.Edge(x[i], dp[i]).q_m3_per_s;
    EXPECT_TRUE(IsNearRelative(q_edge[i], truth, kSameLaw, run.name + " q_valve_true [m^3/s]"));
    EXPECT_GT(q_edge[i], 0.0);
    if (!out) continue;
    // The meter sees the cap port's flow, negative while the blank side empties; the line and
    // the chamber's compressibility keep it within a few % of the edge's at a steady speed.
    constexpr double kLineAndCompressibility = 0.05;
    EXPECT_TRUE(IsNearRelative(-q_meter[i], q_edge[i], kLineAndCompressibility, run.name + " -q_true [m^3/s]"));
    EXPECT_LT(theta.back(), theta.front()) << run.name << ": the arm must come down";
  }
}

}  // namespace
}  // namespace valvemap::sim

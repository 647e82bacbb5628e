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
std::vector<std::pair<std::string, std::function<Expected<std::vector<SimulatedRun>>(const SimulationSetup&)>>> ShortProcedures() {
  return {
      {"static-flow", [](const SimulationSetup& s) {
         StaticFlowOptions o;
         o.spool_m = {1.6e-3};
         o.load_Pa = {1e6, 3e6};
         o.step_duration_s = 10.0;
         return SimulateStaticFlow(s, o);
       }},
      {"low-flow", [](const SimulationSetup& s) {
         LowFlowOptions o;
         o.spool_m = {1.6e-3};
         o.supply_Pa = {4.13e6};
         o.max_duration_s = 2.0;
         return SimulateLowFlow(s, o);
       }},
      {"primary-static", [](const SimulationSetup& s) {
         PrimaryStaticOptions o;
         o.supply_Pa = {5.17e6};
         o.repeats = 1;
         o.step_duration_s = 1.0;
         return SimulatePrimaryStatic(s, o);
       }},
      {"primary-step", [](const SimulationSetup& s) { return SimulatePrimaryStep(s, PrimaryStepOptions{}); }},
      {"primary-ramp", [](const SimulationSetup& s) {
         PrimaryRampOptions o;
         o.ramp_rate_V_per_s = 5.0;
         return SimulatePrimaryRamp(s, o);
       }},
      {"main-step", [](const SimulationSetup& s) {
         MainStepOptions o;
         o.duration_s = 5.0;
         return SimulateMainStep(s, o);
       }},
      {"sinusoid", [](const SimulationSetup& s) {
         SinusoidOptions o;
         o.frequency_Hz = {0.2};
         o.supply_Pa = {5.52e6};
         o.duration_s = 3.0;
         return SimulateSinusoid(s, o);
       }},
      {"freq-response", [](const SimulationSetup& s) {
         FreqResponseOptions o;
         o.signals = {"chirp", "multisine"};
         o.amplitude_pct = {25.0};
         o.duration_s = 2.0;
         return SimulateFreqResponse(s, o);
       }},
  };
}

// Done when: every procedure writes logs that ingestion reads with no --column/--unit flags.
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

// Done when: a run with the same seed is byte-identical; another seed changes the noise.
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

}  // namespace
}  // namespace valvemap::sim

namespace valvemap::sim {
namespace {

// Done when: a retraction run lowers the arm with the spool negative and its q_valve_true is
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

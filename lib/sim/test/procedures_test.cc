#include "sim/procedures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "log/csv_reader.h"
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

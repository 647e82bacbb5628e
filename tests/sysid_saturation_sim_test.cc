// The two saturations (stage/saturation_estimate.h) identified by sysid static and sysid step from
// the virtual rig's recordings past them, and sysid design taking the saturation as its output
// limit,, against the default rig's command saturation (+-3 V)
// and spool travel (+-4 mm); recordings that stay inside report no limit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/procedures.h"
#include "simulated_runs.h"
#include "stage/saturation_estimate.h"
#include "stream_capture.h"
#include "sysid/design_command.h"
#include "sysid/static_command.h"
#include "sysid/step_command.h"
#include "thesis_plant_document.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

constexpr double kLimitTolerance = 0.05;  // the acceptance: within 5 % of the rig's limits

// The primary-stage document of the default staircases with ramps to +-peak_V (written to
// `path` when given), on the default rig or one whose command saturates at `saturation_V`.
nlohmann::json StaticDocument(const std::string& name, double peak_V, std::string* path = nullptr,
                              std::optional<double> saturation_V = std::nullopt) {
  sim::SimulationSetup setup;
  if (saturation_V) setup.rig.primary_stage.saturation_V = *saturation_V;
  const std::filesystem::path folder = testing::FreshFolder("valvemap_saturation_sim_", name);
  StaticCommandOptions statics;
  statics.files = testing::WriteSimulatedRuns(sim::SimulatePrimaryStatic(setup, {}), folder / "static");
  sim::PrimaryRampOptions ramp;
  ramp.peak_V = peak_V;
  statics.ramps = testing::WriteSimulatedRuns(sim::SimulatePrimaryRamp(setup, ramp), folder / "ramp");
  statics.output_options.json = true;
  statics.output_options.output_path = (folder / "primary.json").string();
  std::ostringstream out;
  EXPECT_EQ(RunStatic(statics, out), 0);
  if (path) *path = statics.output_options.output_path;
  return nlohmann::json::parse(out.str());
}

TEST(SaturationSimTest, RampsPastTheLinearRangeGiveTheCommandSaturation) {
  const nlohmann::json document = StaticDocument("ramp5", 5.0);
  ASSERT_TRUE(document["saturation_V"].is_number());
  EXPECT_TRUE(IsNearRelative(document["saturation_V"], sim::SimulationSetup{}.rig.primary_stage.saturation_V,
                             kLimitTolerance, "V_s [V]"));
  EXPECT_GT(document["saturation_se_V"].get<double>(), 0.0);
  EXPECT_FALSE(document.contains("saturation_note"));
}

TEST(SaturationSimTest, RampsInsideTheLinearRangeReportNoSaturation) {
  const nlohmann::json document = StaticDocument("ramp25", 2.5);
  EXPECT_TRUE(document["saturation_V"].is_null());
  EXPECT_TRUE(document["saturation_se_V"].is_null());
  EXPECT_EQ(document["saturation_note"],
            "the ramps stay within the linear range (|V| up to 2.5 V): no command saturation identified");
}

// The controller document designed for the thesis's corner plants with --primary `primary`.
nlohmann::json DesignWith(const std::string& primary) {
  const std::filesystem::path plant = std::filesystem::path(primary).parent_path() / "plant.json";
  std::ofstream(plant) << testing::ThesisPlantDocument();
  DesignCommandOptions design;
  design.plant_path = plant.string();
  design.primary_path = primary;
  design.output.json = true;
  std::ostringstream out;
  EXPECT_EQ(RunDesign(design, out), 0);
  return nlohmann::json::parse(out.str());
}

TEST(SaturationSimTest, DesignTakesTheIdentifiedSaturationAsItsOutputLimit) {
  // A rig saturating at 2.2 V: apart from the design's default +-3 V.
  constexpr double kRigSaturation_V = 2.2;
  std::string primary;
  StaticDocument("design5", 5.0, &primary, kRigSaturation_V);
  const nlohmann::json controller = DesignWith(primary);
  EXPECT_TRUE(
      IsNearRelative(controller["spool_loop"]["voltage_max_V"], kRigSaturation_V, kLimitTolerance, "voltage_max [V]"));
  EXPECT_EQ(controller["spool_loop"]["voltage_min_V"].get<double>(),
            -controller["spool_loop"]["voltage_max_V"].get<double>());
}

TEST(SaturationSimTest, DesignKeepsItsDefaultLimitWithoutAnIdentifiedSaturation) {
  std::string primary;
  StaticDocument("design25", 2.5, &primary);
  testing::CerrCapture errors;
  const nlohmann::json controller = DesignWith(primary);
  EXPECT_EQ(controller["spool_loop"]["voltage_max_V"].get<double>(), ControllerDesignOptions{}.voltage_limit_V);
  EXPECT_EQ(errors.text(),
            "sysid design: warning: " + primary +
                ": the ramps stay within the linear range (|V| up to 2.5 V): no command saturation identified; "
                "output limit +-3 V kept\n");
}

// The main-stage document of the default (Fig. 2.23) steps, with `travel` runs beside them.
nlohmann::json MainDocument(const std::string& name, const std::optional<sim::MainStepOptions>& travel) {
  const sim::SimulationSetup setup;
  const std::filesystem::path folder = testing::FreshFolder("valvemap_saturation_sim_", name);
  StepCommandOptions main;
  main.stage = "main";
  main.files = testing::WriteSimulatedRuns(sim::SimulateMainStep(setup, {}), folder / "main-step");
  if (travel) main.travel = testing::WriteSimulatedRuns(sim::SimulateMainStep(setup, *travel), folder / "travel");
  main.output_options.json = true;
  main.output_options.output_path = (folder / "main.json").string();
  std::ostringstream out;
  EXPECT_EQ(RunStep(main, out), 0);
  return nlohmann::json::parse(out.str());
}

TEST(SaturationSimTest, StepsIntoTheEndStopGiveTheSpoolTravel) {
  // 3 V at 38 degC drives the spool toward ~40 mm: it hits the stop within half a second.
  for (const double volts : {3.0, -3.0, 0.65}) {  // 0.65 V: a target only ~2 times the travel
    sim::MainStepOptions travel;
    travel.command_V = volts;
    travel.temperature_degC = {38.0};
    travel.duration_s = 10.0;
    const nlohmann::json document = MainDocument("travel", travel);
    ASSERT_TRUE(document["spool_limit_m"].is_number()) << volts << " V";
    EXPECT_TRUE(IsNearRelative(document["spool_limit_m"], sim::SimulationSetup{}.rig.main_stage.travel_limit_m,
                               kLimitTolerance, "travel [m] at " + std::to_string(volts) + " V"));
    EXPECT_GT(document["spool_limit_se_m"].get<double>(), 0.0);
  }
}

TEST(SaturationSimTest, StepsThatSettleInsideTheTravelReportNoLimit) {
  const nlohmann::json document = MainDocument("settled", std::nullopt);
  EXPECT_TRUE(document["spool_limit_m"].is_null());
  EXPECT_TRUE(document["spool_limit_se_m"].is_null());
  const std::string note = document["spool_limit_note"];
  EXPECT_TRUE(note.starts_with("no step drives the spool into an end stop (|x| up to ")) << note;
  EXPECT_TRUE(note.ends_with(" mm): no spool travel limit identified")) << note;
}

TEST(SaturationSimTest, ARampTooShortForTheKneeIsRefused) {
  StageRecord ramp;
  ramp.name = "short.csv";
  ramp.ts_s = 0.01;
  ramp.input = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  ramp.output = {0.0, 1e5, 2e5, 3e5, 3e5, 3e5};
  const Expected<SaturationEstimate> estimate = EstimateCommandSaturation({ramp});
  ASSERT_FALSE(estimate.has_value());
  EXPECT_EQ(estimate.error().message, "short.csv: a ramp needs at least 10 samples moving away from 0 V, found 5");
}

}  // namespace
}  // namespace valvemap

// sysid on the virtual rig's recordings (lib/sim procedures written as CSV, read back through
// ingestion), against the rig's known parameters: the sysid acceptance, simulated recordings.
// The accuracy targets are checked on a rig whose valve is linear (no command play, no spool
// friction): the models fitted are linear, and the default rig's friction and play bias an
// effective gain by design. The default rig is used for what the nonlinearities cause
// (stiction: no motion).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "sim/procedures.h"
#include "sim/valve_stages.h"
#include "simulated_runs.h"
#include "stage/thesis_parameters.h"
#include "stream_capture.h"
#include "sysid/static_command.h"
#include "sysid/step_command.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// The sysid acceptance.
constexpr double kGainLawTolerance = 0.02;
constexpr double kTimeConstantTolerance = 0.05;
constexpr double kDampingTolerance = 0.03;
constexpr double kPoleTolerance = 0.03;
constexpr double kTemperatureFactorTolerance = 0.05;

sim::SimulationSetup LinearRig() {
  sim::SimulationSetup setup;
  setup.rig.primary_stage.hysteresis_half_width_V = 0.0;
  setup.rig.main_stage.stiction_N = 0.0;
  setup.rig.main_stage.coulomb_N = 0.0;
  return setup;
}

nlohmann::json Json(const std::string& text) { return nlohmann::json::parse(text); }

TEST(SysidSimTest, PrimaryGainLawTimeConstantAndMainStageFromTheRig) {
  const sim::SimulationSetup setup = LinearRig();
  const std::filesystem::path folder = testing::FreshFolder("valvemap_sysid_sim_", "linear");
  const sim::Rig& rig = setup.rig;

  // Static: staircases at 3.45, 5.17, 6.89 MPa (the procedure's defaults).
  StaticCommandOptions statics;
  statics.files = testing::WriteSimulatedRuns(sim::SimulatePrimaryStatic(setup, {}), folder / "static");
  statics.output_options.json = true;
  statics.output_options.output_path = (folder / "primary-static.json").string();
  std::ostringstream static_out;
  ASSERT_EQ(RunStatic(statics, static_out), 0);
  const nlohmann::json law = Json(static_out.str())["gain_law"];
  EXPECT_TRUE(IsNearRelative(law["slope_per_V"], rig.primary_stage.gain_slope_per_V, kGainLawTolerance, "a [1/V]"));
  EXPECT_TRUE(
      IsNearRelative(law["offset_Pa_per_V"], rig.primary_stage.gain_offset_Pa_per_V, kGainLawTolerance, "b [Pa/V]"));

  // Steps at one supply pressure (4.48 MPa): a, b held from the static fit, tau identified.
  StepCommandOptions primary;
  primary.files = testing::WriteSimulatedRuns(sim::SimulatePrimaryStep(setup, {}), folder / "primary-step");
  primary.gain_law_path = statics.output_options.output_path;
  primary.output_options.json = true;
  primary.output_options.output_path = (folder / "primary.json").string();
  std::ostringstream primary_out;
  ASSERT_EQ(RunStep(primary, primary_out), 0) << primary_out.str();
  const nlohmann::json primary_doc = Json(primary_out.str());
  EXPECT_TRUE(
      IsNearRelative(primary_doc["tau_s"], rig.primary_stage.time_constant_s, kTimeConstantTolerance, "tau [s]"));

  // Main stage: 0.5 V steps at 28.6, 29.4, 30.2 degC through the identified primary stage,
  // m and k fixed at the measured values (as the thesis does).
  StepCommandOptions main;
  main.stage = "main";
  main.files = testing::WriteSimulatedRuns(sim::SimulateMainStep(setup, {}), folder / "main-step");
  main.primary_path = primary.output_options.output_path;
  main.fix = {"m=" + std::to_string(rig.main_stage.mass_kg), "k=" + std::to_string(rig.main_stage.spring_N_per_m)};
  main.output_options.json = true;
  main.output_options.output_path = (folder / "main.json").string();
  std::ostringstream main_out;
  ASSERT_EQ(RunStep(main, main_out), 0) << main_out.str();
  const nlohmann::json main_doc = Json(main_out.str());
  EXPECT_TRUE(
      IsNearRelative(main_doc["beta_Ns_per_m"], rig.main_stage.damping_Ns_per_m, kDampingTolerance, "beta [N s/m]"));
  const double m = rig.main_stage.mass_kg, beta = rig.main_stage.damping_Ns_per_m, k = rig.main_stage.spring_N_per_m;
  const double dominant = (-beta + std::sqrt(beta * beta - 4.0 * m * k)) / (2.0 * m);
  EXPECT_TRUE(IsNearRelative(main_doc["dominant_pole_rad_s"], dominant, kPoleTolerance, "dominant pole [rad/s]"));
  const nlohmann::json factor = main_doc["temperature_factor"];
  for (const double t : sim::MainStepOptions{}.temperature_degC) {
    const double fitted = factor["c2_per_degC2"].get<double>() * t * t + factor["c1_per_degC"].get<double>() * t +
                          factor["c0"].get<double>();
    EXPECT_TRUE(IsNearRelative(fitted, sim::TemperatureGainFactor(rig.primary_stage, t), kTemperatureFactorTolerance,
                               "K_T at " + std::to_string(t) + " degC"));
  }

  // The same runs with the measured (noisy, 60 Hz) activation pressure as the input.
  StepCommandOptions measured = main;
  measured.primary_path.clear();
  measured.output_options = {true, ""};
  std::ostringstream measured_out;
  ASSERT_EQ(RunStep(measured, measured_out), 0) << measured_out.str();
  EXPECT_TRUE(IsNearRelative(Json(measured_out.str())["beta_Ns_per_m"], beta, kDampingTolerance,
                             "beta from measured dP [N s/m]"));

  // The combined plant from the two documents: corners over the tested ranges (eqs 2.36-2.38).
  StepCommandOptions valve;
  valve.stage = "valve";
  valve.primary_path = primary.output_options.output_path;
  valve.main_path = main.output_options.output_path;
  valve.supply_range_Pa = {thesis::kSpoolTestSupplyRange_Pa[0], thesis::kSpoolTestSupplyRange_Pa[1]};
  valve.output_options.json = true;
  std::ostringstream valve_out;
  ASSERT_EQ(RunStep(valve, valve_out), 0) << valve_out.str();
  const nlohmann::json plant = Json(valve_out.str());
  EXPECT_EQ(plant["schema"], "valvemap/valve-plant/1");
  ASSERT_EQ(plant["corners"].size(), 2u);
  const nlohmann::json& high = plant["corners"][0];
  // Denominator (s + 1/tau_p)(m s^2 + beta s + k): leading m, constant k / tau_p.
  const double tau = primary_doc["tau_s"];
  EXPECT_TRUE(IsNearRelative(high["denominator"][0], m, kDampingTolerance, "corner s^3 coefficient"));
  EXPECT_TRUE(IsNearRelative(high["denominator"][3], k / tau, kTimeConstantTolerance, "corner s^0 coefficient"));
  // DC gain K_T K_p(Ps) A_p / k at the high corner (6.89 MPa, 30.2 degC).
  const double expected_gain = sim::TemperatureGainFactor(rig.primary_stage, 30.2) *
                               sim::PrimaryGain(rig.primary_stage, thesis::kSpoolTestSupplyRange_Pa[1]) *
                               rig.main_stage.pilot_area_m2 / k;
  EXPECT_TRUE(
      IsNearRelative(high["dc_gain_m_per_V"], expected_gain, kTemperatureFactorTolerance, "high corner DC gain [m/V]"));
}

TEST(SysidSimTest, DefaultRigColdRunDoesNotMoveAndBoundsStiction) {
  sim::SimulationSetup setup;  // thesis rig: stiction 0.8 N, K_T = 0 below ~28.45 degC
  const std::filesystem::path folder = testing::FreshFolder("valvemap_sysid_sim_", "cold");
  sim::MainStepOptions procedure;
  procedure.temperature_degC = {28.0, 29.4, 30.2};
  procedure.duration_s = 30.0;
  StepCommandOptions main;
  main.stage = "main";
  main.files = testing::WriteSimulatedRuns(sim::SimulateMainStep(setup, procedure), folder);
  main.input = "dp_pilot";  // measured activation pressure as the input
  main.fix = {"m=" + std::to_string(thesis::kSpoolMass_kg), "k=" + std::to_string(thesis::kSpringRate_N_per_m)};
  main.min_fit_pct = 0.0;
  main.output_options.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunStep(main, out), 0);
  const nlohmann::json doc = Json(out.str());
  ASSERT_EQ(doc["stiction"]["runs"].size(), 1u);
  EXPECT_NE(doc["stiction"]["runs"][0]["file"].get<std::string>().find("28"), std::string::npos);
  EXPECT_EQ(doc["runs"].size(), 2u);
}

// A ports-blocked primary-stage test whose rig logged the pilot chambers as P1 and P2 [psi]
// instead of dp_pilot: the same runs, the dP rewritten as two port pressures, fit to the same
// tau and gains with no --output flag. Both files carry 17 significant digits, so the two dPs
// agree to a few 1e-15 (psi conversions, P1 - P2 at ~3e6 Pa); 1e-6 leaves the solver's own
// stopping tolerance room.
constexpr double kRewrittenColumnsTolerance = 1e-6;

nlohmann::json FitPrimarySteps(const std::vector<std::string>& files, std::string* warnings) {
  StepCommandOptions options;
  options.files = files;
  options.free_gain = true;  // one supply pressure: a gain per run, no gain law needed
  options.output_options.json = true;
  std::ostringstream out;
  testing::CerrCapture cerr;
  EXPECT_EQ(RunStep(options, out), 0) << cerr.text();
  *warnings = cerr.text();
  return Json(out.str());
}

TEST(SysidSimTest, PrimaryStepWithPortPressuresInsteadOfPilotDpFitsTheSame) {
  const sim::SimulationSetup setup = LinearRig();
  const std::filesystem::path folder = testing::FreshFolder("valvemap_sysid_sim_", "ports");
  Expected<std::vector<sim::SimulatedRun>> runs = sim::SimulatePrimaryStep(setup, {});
  ASSERT_TRUE(runs.has_value());
  std::vector<sim::SimulatedRun> ported = *runs;
  for (sim::SimulatedRun& run : *runs) {
    for (OutputColumn& column : run.columns) column.significant_digits = 17;
  }
  for (sim::SimulatedRun& run : ported) {
    const std::vector<double> dp = run.Values("dp_pilot");
    std::vector<double> p2 = run.Values("ps");
    for (double& p : p2) p *= 0.5;  // a chamber pressure near half supply, as the pilot sets it
    std::vector<double> p1 = p2;
    for (std::size_t i = 0; i < p1.size(); ++i) p1[i] += dp[i];
    std::erase_if(run.columns, [](const OutputColumn& c) { return c.name.starts_with("dp_pilot"); });
    run.columns.push_back({"P1", "psi", p1, 17});
    run.columns.push_back({"P2", "psi", p2, 17});
    for (OutputColumn& column : run.columns) column.significant_digits = 17;
  }
  std::string pilot_warnings, port_warnings;
  const nlohmann::json pilot = FitPrimarySteps(testing::WriteSimulatedRuns(*runs, folder / "pilot"), &pilot_warnings);
  const std::vector<std::string> port_files = testing::WriteSimulatedRuns(ported, folder / "ports");
  const nlohmann::json port = FitPrimarySteps(port_files, &port_warnings);

  EXPECT_EQ(pilot_warnings.find("dp = p1 - p2"), std::string::npos) << pilot_warnings;
  for (const std::string& file : port_files) {
    EXPECT_NE(port_warnings.find("sysid step: " + file +
                                 ": no dp_pilot column; the primary-stage dP is taken as dp = p1 - p2\n"),
              std::string::npos)
        << port_warnings;
  }
  EXPECT_TRUE(IsNearRelative(port["tau_s"], pilot["tau_s"], kRewrittenColumnsTolerance, "tau [s]"));
  EXPECT_TRUE(IsNearRelative(pilot["tau_s"], setup.rig.primary_stage.time_constant_s, kTimeConstantTolerance,
                             "tau against the rig [s]"));
  const nlohmann::json& pilot_runs = pilot["fit"]["runs"];
  const nlohmann::json& port_runs = port["fit"]["runs"];
  ASSERT_EQ(port_runs.size(), pilot_runs.size());
  for (std::size_t r = 0; r < pilot_runs.size(); ++r) {
    EXPECT_TRUE(IsNearRelative(port_runs[r]["gain_Pa_per_V"], pilot_runs[r]["gain_Pa_per_V"],
                               kRewrittenColumnsTolerance, "K_p of run " + std::to_string(r) + " [Pa/V]"));
  }
}

}  // namespace
}  // namespace valvemap

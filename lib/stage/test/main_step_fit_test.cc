// Main stage identification on synthetic 0.5 V step tests (Sec. 2.2.3): the thesis's valve
// (eq 2.36) at 4.48 MPa and the three tested temperatures, K_T from eq 2.28, LVDT noise.
#include "stage/main_step_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "stage/lti_simulation.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// The sysid acceptance: damping within 3 % with m, k fixed; dominant pole within 3 %; K_T at the
// tested temperatures within 5 %.
constexpr double kDampingTolerance = 0.03;
constexpr double kPoleTolerance = 0.03;
constexpr double kTemperatureFactorTolerance = 0.05;
constexpr double kLvdtNoise_m = 2e-6;
constexpr double kSupply_Pa = 4.48e6;

StageRecord Simulate(const TransferFunction& g, double step, double temperature, unsigned seed) {
  const double ts = 0.01;  // 100 Hz, 50 s records (Fig. 2.23)
  std::vector<double> input(5000, 0.0);
  std::fill(input.begin() + 100, input.end(), step);
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, kLvdtNoise_m);
  StageRecord record;
  record.name = "main-" + std::to_string(seed);
  record.ts_s = ts;
  record.input = input;
  record.output = SimulateResponse(g, input, ts);
  for (double& x : record.output) x += noise(random);
  record.supply_Pa = kSupply_Pa;
  record.temperature_degC = temperature;
  return record;
}

MainStepOptions ThesisOptions() {
  MainStepOptions options;
  options.fixed = {{"m_kg", thesis::kSpoolMass_kg}, {"k_N_per_m", thesis::kSpringRate_N_per_m}};
  options.pilot_area_m2 = thesis::kPilotArea_m2;
  return options;
}

TEST(MainStepFitTest, VoltageStepsGiveDampingAndTemperatureFactor) {
  const ValvePlant truth{ThesisPrimaryStage(), ThesisMainStage()};
  std::vector<StageRecord> runs;
  unsigned seed = 1;
  for (double temperature : thesis::kMainStepTemperatures_degC) {
    const double k_t = *truth.main.temperature_factor->At(temperature);
    runs.push_back(Simulate(truth.PositionFromVoltage(kSupply_Pa, k_t), 0.5, temperature, seed++));
  }
  // A command too small to move the spool: recorded as no motion (stiction), not fitted.
  StageRecord still = runs.front();
  still.name = "still";
  std::fill(still.output.begin(), still.output.end(), 1e-6);
  runs.push_back(still);

  MainStepOptions options = ThesisOptions();
  options.primary = ThesisPrimaryStage();
  const Expected<MainStepFit> fit = FitMainStep(runs, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_TRUE(fit->fit.summary.IsSolutionUsable()) << fit->fit.summary.BriefReport();
  EXPECT_TRUE(
      IsNearRelative(fit->model.beta_Ns_per_m, thesis::kEffectiveDamping_Ns_per_m, kDampingTolerance, "beta [N s/m]"));
  EXPECT_TRUE(IsNearRelative(fit->model.DominantPole_rad_s(), truth.main.DominantPole_rad_s(), kPoleTolerance,
                             "dominant pole [rad/s]"));
  ASSERT_TRUE(fit->model.temperature_factor.has_value());
  for (double temperature : thesis::kMainStepTemperatures_degC) {
    const std::optional<double> fitted = fit->model.temperature_factor->At(temperature);
    ASSERT_TRUE(fitted.has_value());
    EXPECT_TRUE(IsNearRelative(*fitted, *truth.main.temperature_factor->At(temperature), kTemperatureFactorTolerance,
                               "K_T at " + std::to_string(temperature) + " degC"));
  }
  EXPECT_FALSE(fit->model.temperature_factor->At(36.0).has_value());  // never extrapolated
  ASSERT_EQ(fit->no_motion.size(), 1u);
  EXPECT_EQ(fit->no_motion[0].name, "still");
  EXPECT_GT(fit->fit.overall.fit_pct, 95.0);
}

TEST(MainStepFitTest, MeasuredPressureInputGivesDamping) {
  const MainStageModel truth = ThesisMainStage();
  std::vector<StageRecord> runs{Simulate(truth.PositionFromPressure(), 3e4, 30.0, 5)};
  const Expected<MainStepFit> fit = FitMainStep(runs, ThesisOptions());
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_TRUE(IsNearRelative(fit->model.beta_Ns_per_m, truth.beta_Ns_per_m, kDampingTolerance, "beta [N s/m]"));
  ASSERT_TRUE(fit->fit.standard_errors.has_value());
  EXPECT_EQ((*fit->fit.standard_errors)[0], 0.0);  // m fixed
  EXPECT_GT((*fit->fit.standard_errors)[1], 0.0);
}

TEST(MainStepFitTest, TemperatureFactorWithFreeSpringIsAUsageError) {
  const ValvePlant truth{ThesisPrimaryStage(), ThesisMainStage()};
  std::vector<StageRecord> runs;
  for (double temperature : {29.4, 30.2}) {
    runs.push_back(Simulate(truth.PositionFromVoltage(kSupply_Pa, *truth.main.temperature_factor->At(temperature)), 0.5,
                            temperature, 9));
  }
  MainStepOptions options = ThesisOptions();
  options.fixed.erase("k_N_per_m");
  options.primary = ThesisPrimaryStage();
  const Expected<MainStepFit> fit = FitMainStep(runs, options);
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().kind, Error::Kind::kUsage);
}

}  // namespace
}  // namespace valvemap

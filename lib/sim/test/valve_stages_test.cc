#include "sim/valve_stages.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/procedures.h"
#include "tolerance.h"

namespace valvemap::sim {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

constexpr double kMPa = 1e6;

// The exact discretisation reproduces a linear system's sampled response to rounding.
constexpr double kExactDiscretisation = 1e-9;  // relative

Rig FrictionlessRig() {
  Rig rig = DefaultRig();
  rig.main_stage.stiction_N = 0.0;
  rig.main_stage.coulomb_N = 0.0;
  rig.primary_stage.hysteresis_half_width_V = 0.0;
  return rig;
}

TEST(TemperatureGainFactor, FollowsEq228OnItsRisingBranchAndIsOneAtThePrimaryTestTemperature) {
  const PrimaryStageParameters p = DefaultRig().primary_stage;
  for (const double t : {28.6, 29.4, 30.2, 31.0}) {  // eq 2.28 as printed
    EXPECT_TRUE(IsNearRelative(TemperatureGainFactor(p, t), -0.055 * t * t + 3.466 * t - 54.091, 1e-12, "K_T"));
  }
  EXPECT_EQ(TemperatureGainFactor(p, 27.0), 0.0);  // no response below ~28 degC (Fig. 2.23)
  EXPECT_EQ(TemperatureGainFactor(p, 38.0), 1.0);
  EXPECT_EQ(TemperatureGainFactor(p, 45.0), 1.0);
  // Continuous and rising between the vertex (31.5 degC) and 38 degC.
  EXPECT_TRUE(IsNearRelative(TemperatureGainFactor(p, 31.5), -0.055 * 31.5 * 31.5 + 3.466 * 31.5 - 54.091, 1e-9,
                             "K_T(vertex)"));
  EXPECT_LT(TemperatureGainFactor(p, 33.0), TemperatureGainFactor(p, 36.0));
}

// Checked: primary static gain equals a Ps + b (eq 2.17), from the simulated staircase.
TEST(PrimaryStage, StaticGainEqualsAPsPlusB) {
  PrimaryStaticOptions options;
  options.repeats = 1;
  const Expected<std::vector<SimulatedRun>> runs = SimulatePrimaryStatic(SimulationSetup{}, options);
  ASSERT_TRUE(runs.has_value());
  const PrimaryStageParameters p = DefaultRig().primary_stage;
  ASSERT_EQ(runs->size(), options.supply_Pa.size());
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const SimulatedRun& run = (*runs)[i];
    const auto& t = run.Values("t");
    const auto& dp = run.Values("dp_pilot_true");
    // Last sample of the 0.5 V and the 2.5 V step (each 5 s = 1000 tau_p: settled exactly).
    const auto at = [&](double time) {
      return dp[static_cast<std::size_t>(std::lround(time * options.sample_rate_Hz))];
    };
    // Staircase: step n (n = 0..5) holds n * 0.5 V over [5n, 5n + 5) s; compare 2.5 V and 0.5 V.
    const double slope = (at(6.0 * options.step_duration_s - 0.01) - at(2.0 * options.step_duration_s - 0.01)) /
                         (5.0 * options.step_V - 1.0 * options.step_V);
    const double ps = options.supply_Pa[i];
    // Hysteresis shifts the whole staircase by h K_p (a constant): it cancels in the slope. The
    // supply droops by R_relief x the plugged ports' leakage (a few Pa): K_p moves by < 1e-5.
    constexpr double kSupplyDroop = 1e-5;
    EXPECT_TRUE(IsNearRelative(slope, p.gain_slope_per_V * ps + p.gain_offset_Pa_per_V, kSupplyDroop,
                               "dP/V at " + std::to_string(ps / kMPa) + " MPa [Pa/V]"));
    EXPECT_TRUE(IsNearAbsolute(t.back(), 30.0, 1e-9, "record length [s]"));
  }
}

TEST(PrimaryStage, StepIsTheFirstOrderLagSampledExactly) {
  const Rig rig = FrictionlessRig();
  constexpr double kStep_s = 1e-4;
  ValveStages valve(rig.primary_stage, rig.main_stage, kStep_s);
  const double ps = 4.48 * kMPa, v = 1.5;
  const double gain = PrimaryGain(rig.primary_stage, ps);
  for (int n = 1; n <= 200; ++n) {
    valve.Step(v, ps, 38.0);
    const double expected = gain * v * (1.0 - std::exp(-n * kStep_s / rig.primary_stage.time_constant_s));
    ASSERT_TRUE(IsNearRelative(valve.pilot_pressure_Pa(), expected, kExactDiscretisation, "dP [Pa]"));
  }
}

TEST(PrimaryStage, SaturatesBeyondThreeVoltsAndItsHysteresisIsUnderTwoPercent) {
  const Rig rig = DefaultRig();
  ValveStages valve(rig.primary_stage, rig.main_stage, 1e-3);
  const double ps = 5.17 * kMPa;
  const double gain = PrimaryGain(rig.primary_stage, ps);
  for (int i = 0; i < 1000; ++i) valve.Step(5.0, ps, 38.0);
  EXPECT_TRUE(IsNearRelative(valve.pilot_pressure_Pa(), gain * (3.0 - rig.primary_stage.hysteresis_half_width_V),
                             kExactDiscretisation, "saturated dP [Pa]"));
  // Loop width at 1.5 V, up minus down, relative to the dP at 3 V (Sec. 2.2.1.5: < 2 %).
  ValveStages up(rig.primary_stage, rig.main_stage, 1e-3), down(rig.primary_stage, rig.main_stage, 1e-3);
  for (int i = 0; i < 1000; ++i) {
    up.Step(1.5, ps, 38.0);
    down.Step(3.0, ps, 38.0);
  }
  for (int i = 0; i < 1000; ++i) down.Step(1.5, ps, 38.0);
  const double width = (down.pilot_pressure_Pa() - up.pilot_pressure_Pa()) / (gain * 3.0);
  EXPECT_GT(width, 0.0);
  EXPECT_LT(width, 0.02);
}

// Checked: the main-stage step settles with the dominant pole of m s^2 + beta s + k to 1 %.
TEST(MainStage, StepSettlesWithTheDominantPole) {
  const Rig rig = FrictionlessRig();
  const MainStageParameters& m = rig.main_stage;
  const double dominant =
      (-m.damping_Ns_per_m + std::sqrt(m.damping_Ns_per_m * m.damping_Ns_per_m - 4.0 * m.mass_kg * m.spring_N_per_m)) /
      (2.0 * m.mass_kg);
  EXPECT_TRUE(IsNearRelative(dominant, -0.2048, 1e-3, "dominant pole [rad/s]"));  // ~ -k / beta*

  MainStepOptions options;
  options.temperature_degC = {30.2};
  SimulationSetup setup;
  setup.rig = rig;
  const Expected<std::vector<SimulatedRun>> runs = SimulateMainStep(setup, options);
  ASSERT_TRUE(runs.has_value());
  const auto& t = runs->front().Values("t");
  const auto& x = runs->front().Values("x_true");
  const double x_final = m.pilot_area_m2 * PrimaryGain(rig.primary_stage, options.supply_Pa) *
                         TemperatureGainFactor(rig.primary_stage, 30.2) * options.command_V / m.spring_N_per_m;
  // After 0.5 s the fast poles (-200, -8.4e4 rad/s) have died out: x = x_f (1 - e^{p t}) to
  // within their residue on the slow mode, |p| / 200 ~ 0.1 %. The target is 1 % of x_f.
  constexpr double kSettlingTolerance = 0.01;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double since = t[i] - options.step_time_s;
    if (since < 0.5) continue;
    const double expected = x_final * (1.0 - std::exp(dominant * since));
    ASSERT_TRUE(IsNearAbsolute(x[i], expected, kSettlingTolerance * x_final, "x [m] at t = " + std::to_string(t[i])));
  }
}

TEST(MainStage, StictionHoldsTheSpoolAndTheTravelIsLimited) {
  const Rig rig = DefaultRig();
  ValveStages cold(rig.primary_stage, rig.main_stage, 1e-3);
  // K_T(28.5 degC) = 0.016: A_p dP ~ 0.39 N, under the 0.8 N break-away force.
  for (int i = 0; i < 2000; ++i) cold.Step(0.5, 4.48 * kMPa, 28.5);
  EXPECT_EQ(cold.spool_m(), 0.0);
  ValveStages hot(rig.primary_stage, rig.main_stage, 1e-3);
  for (int i = 0; i < 60000; ++i) hot.Step(3.0, 4.48 * kMPa, 38.0);
  EXPECT_EQ(hot.spool_m(), rig.main_stage.travel_limit_m);
}

}  // namespace
}  // namespace valvemap::sim

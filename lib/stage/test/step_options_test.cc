// What `sysid step` hands the stage fits: the --fix items as the main stage's held parameters
// (m, beta, k for m_kg, beta_Ns_per_m, k_N_per_m, eq 2.34), and the corners' operating range
// (eqs 2.37-2.38), by default the tested supplies and temperatures, replaced where given.
#include <gtest/gtest.h>

#include "stage/main_step_fit.h"
#include "stage/thesis_parameters.h"
#include "stage/valve_plant.h"

namespace valvemap {
namespace {

TEST(StepOptionsTest, FixItemsNameTheMainStagesParameters) {
  Expected<std::map<std::string, double>> fixed =
      ParseFixedParameters({"m=0.2174", "k=3720", "beta=1.8e4", "k_t_30=1"});
  ASSERT_TRUE(fixed.has_value()) << fixed.error().message;
  EXPECT_EQ(*fixed, (std::map<std::string, double>{{"beta_Ns_per_m", 1.8e4},
                                                   {"k_N_per_m", thesis::kSpringRate_N_per_m},
                                                   {"k_t_30", 1.0},
                                                   {"m_kg", thesis::kSpoolMass_kg}}));
  Expected<std::map<std::string, double>> bad = ParseFixedParameters({"m0.2174"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(bad.error().message, "--fix m0.2174: expected NAME=VALUE, e.g. m=0.2174");
  bad = ParseFixedParameters({"k=3.7e"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().message, "--fix k=3.7e: the value is not a number");
  bad = ParseFixedParameters({"k=3720 N/m"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().message, "--fix k=3720 N/m: the value is not a number");
}

ValvePlant TestedPlant() {
  ValvePlant plant;
  plant.primary.supply_min_Pa = 3.44e6;
  plant.primary.supply_max_Pa = 6.89e6;
  return plant;
}

TEST(StepOptionsTest, TheCornersDefaultToTheTestedRanges) {
  ValvePlant plant = TestedPlant();
  // No K_T and no run temperatures: 0 degC (K_T = 1 throughout).
  Expected<OperatingRange> range = CornerOperatingRange(plant, {}, {});
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->supply_min_Pa, 3.44e6);
  EXPECT_EQ(range->supply_max_Pa, 6.89e6);
  EXPECT_EQ(range->temperature_min_degC, 0.0);
  EXPECT_EQ(range->temperature_max_degC, 0.0);
  EXPECT_FALSE(range->high_temperature_factor.has_value());
  // The fitted runs' temperatures (the thesis's 28.6, 29.4, 30.2 degC, Fig. 2.26).
  range = CornerOperatingRange(plant, {29.4, 30.2, 28.6}, {});
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->temperature_min_degC, 28.6);
  EXPECT_EQ(range->temperature_max_degC, 30.2);
  // K_T's validity range wins over the runs'.
  plant.main.temperature_factor = TemperatureFactor{};
  plant.main.temperature_factor->min_degC = 28.0;
  plant.main.temperature_factor->max_degC = 31.0;
  range = CornerOperatingRange(plant, {29.4}, {});
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->temperature_min_degC, 28.0);
  EXPECT_EQ(range->temperature_max_degC, 31.0);
}

TEST(StepOptionsTest, AGivenRangeReplacesTheTestedOne) {
  Expected<OperatingRange> range =
      CornerOperatingRange(TestedPlant(), {29.4}, {{3.45e6, 6.89e6}, {29.0, 36.0}, {1.084, 0.335}});
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->supply_min_Pa, 3.45e6);
  EXPECT_EQ(range->supply_max_Pa, 6.89e6);
  EXPECT_EQ(range->temperature_min_degC, 29.0);
  EXPECT_EQ(range->temperature_max_degC, 36.0);
  EXPECT_EQ(range->high_temperature_factor, 1.084);
  EXPECT_EQ(range->low_temperature_factor, 0.335);
  const auto error = [](const OperatingRangeChoice& choice) {
    Expected<OperatingRange> r = CornerOperatingRange(TestedPlant(), {}, choice);
    return r ? std::string("accepted") : r.error().message;
  };
  EXPECT_EQ(error({{6.89e6, 3.45e6}, {}, {}}), "--supply-range-pa: expected MIN,MAX with MIN <= MAX");
  EXPECT_EQ(error({{}, {29.0}, {}}), "--temperature-range-degc: expected MIN,MAX with MIN <= MAX");
  EXPECT_EQ(error({{}, {}, {1.0, 0.5, 0.2}}), "--corner-kt: expected HIGH,LOW");
}

}  // namespace
}  // namespace valvemap

#include "sim/fleet_lot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace valvemap::sim {
namespace {

// A lot of 200 from seed 7 with the stated distributions.
std::vector<FleetValve> Lot200() {
  Expected<std::vector<FleetValve>> lot = DrawFleet(DefaultRig(), 7, FleetOptions{});
  EXPECT_TRUE(lot.has_value());
  return lot ? *lot : std::vector<FleetValve>{};
}

TEST(FleetLotTest, SerialsAndDefectCountAreTheStatedOnes) {
  const std::vector<FleetValve> lot = Lot200();
  ASSERT_EQ(lot.size(), 200u);
  EXPECT_EQ(lot.front().serial, "SN-0001");
  EXPECT_EQ(lot.back().serial, "SN-0200");
  // 3 % of 200 valves, and with six defects every one of the four parameters is among them.
  std::set<int> kinds;
  int defective = 0;
  for (const FleetValve& valve : lot) {
    if (valve.defect < 0) continue;
    ++defective;
    kinds.insert(valve.defect);
  }
  EXPECT_EQ(defective, 6);
  EXPECT_EQ(kinds.size(), 4u);
}

TEST(FleetLotTest, InToleranceDrawsStayInsideTheTruncationAndDefectsSitAtTheirOffset) {
  const std::vector<FleetDistribution> distributions = DefaultFleetDistributions();
  // Exact to rounding: a defect is nominal +- defect, one addition.
  constexpr double kRoundingTolerance = 1e-15;
  for (const FleetValve& valve : Lot200()) {
    for (std::size_t p = 0; p < distributions.size(); ++p) {
      const FleetDistribution& d = distributions[p];
      const double offset = std::abs(valve.drawn[p] - d.nominal);
      if (static_cast<int>(p) == valve.defect) {
        EXPECT_NEAR(offset, d.defect, kRoundingTolerance) << valve.serial;
      } else {
        EXPECT_LE(offset, d.sd * d.truncation_sd) << valve.serial << " " << ToString(d.parameter);
      }
    }
  }
}

TEST(FleetLotTest, DrawnParametersAreAppliedToTheValve) {
  const Rig base = DefaultRig();
  const FleetValve valve = Lot200()[41];
  constexpr double kRelative = 1e-15;  // one multiplication
  EXPECT_NEAR(valve.rig.metering_edge.full_area_gradient_m, base.metering_edge.full_area_gradient_m * valve.drawn[0],
              kRelative * base.metering_edge.full_area_gradient_m);
  EXPECT_NEAR(valve.rig.metering_edge.notch_end_m - base.metering_edge.notch_end_m, valve.drawn[1], 1e-18);
  EXPECT_NEAR(valve.rig.metering_edge.overlap_m - base.metering_edge.overlap_m, valve.drawn[1], 1e-18);
  EXPECT_NEAR(valve.rig.main_stage.spring_N_per_m, base.main_stage.spring_N_per_m * valve.drawn[2],
              kRelative * base.main_stage.spring_N_per_m);
  EXPECT_NEAR(valve.rig.main_stage.damping_Ns_per_m, base.main_stage.damping_Ns_per_m * valve.drawn[3],
              kRelative * base.main_stage.damping_Ns_per_m);
}

TEST(FleetLotTest, TheSpreadHasTheStatedStandardDeviation) {
  // The spring-rate factor of the in-tolerance valves: sd 0.02 truncated at 2 sd has standard
  // deviation 0.02 x 0.880 (truncated normal); 194 draws estimate it within 3 x 0.88 x 0.02 /
  // sqrt(2 x 194) (the standard error of a standard deviation).
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (const FleetValve& valve : Lot200()) {
    if (valve.defect == 2) continue;
    sum += valve.drawn[2];
    sum2 += valve.drawn[2] * valve.drawn[2];
    ++n;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  const double expected_sd = 0.02 * 0.880;
  EXPECT_NEAR(sd, expected_sd, 3.0 * expected_sd / std::sqrt(2.0 * n));
  EXPECT_NEAR(mean, 1.0, 3.0 * expected_sd / std::sqrt(static_cast<double>(n)));
}

TEST(FleetLotTest, TheSameSeedGivesTheSameLotAndAnotherSeedAnother) {
  const std::vector<FleetValve> a = Lot200();
  const std::vector<FleetValve> b = Lot200();
  const std::vector<FleetValve> c = *DrawFleet(DefaultRig(), 8, FleetOptions{});
  EXPECT_EQ(FleetTruthDocument(7, FleetOptions{}, a).dump(), FleetTruthDocument(7, FleetOptions{}, b).dump());
  EXPECT_NE(a[0].drawn, c[0].drawn);
  EXPECT_NE(a[0].recording_seed, c[0].recording_seed);
}

TEST(FleetLotTest, TruthListsExactlyTheDefectiveValves) {
  const std::vector<FleetValve> lot = Lot200();
  const nlohmann::ordered_json truth = FleetTruthDocument(7, FleetOptions{}, lot);
  std::vector<std::string> listed;
  for (const auto& entry : truth["out_of_tolerance"]) listed.push_back(entry["serial"]);
  std::vector<std::string> defective;
  for (const FleetValve& valve : lot) {
    if (valve.defect >= 0) defective.push_back(valve.serial);
  }
  EXPECT_EQ(listed, defective);
  EXPECT_EQ(truth["lot"].size(), 200u);
  EXPECT_EQ(truth["seed"], 7);
}

TEST(FleetLotTest, BadLotSizesAreUsageErrors) {
  FleetOptions none;
  none.valves = 0;
  EXPECT_EQ(DrawFleet(DefaultRig(), 1, none).error().message, "--valves: expected 1 to 9999 valves, got 0");
  FleetOptions too_many;
  too_many.valves = 3;
  too_many.out_of_tolerance = 4;
  EXPECT_EQ(DrawFleet(DefaultRig(), 1, too_many).error().message, "--out-of-tolerance: expected 0 to 3 valves, got 4");
}

}  // namespace
}  // namespace valvemap::sim

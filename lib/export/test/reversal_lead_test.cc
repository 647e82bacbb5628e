// The reversal lead: half the crossing of the overlap at the slew rate, from each map's opening
// start, against maps whose opening start is known in closed form.
#include "export/reversal_lead.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tolerance.h"

namespace valvemap {
namespace {

// Eq 3.8 with m = 0 and b(x) = C4 (1 - e^{C6 (x - x0)}): K is zero exactly at x0, Q rises beyond.
vm_valve_map OverlappedMap(double x0_m) {
  constexpr double c4 = 1e-4, c6 = -2000.0;
  vm_valve_map map{};
  map.c[3] = c4;
  map.c[4] = -c4 * std::exp(-c6 * x0_m);
  map.c[5] = c6;
  map.spool_min_m = 0.5 * x0_m;
  map.spool_max_m = 4e-3;
  map.domain = {x0_m, 4e-3, 1e6, 5e6, 0, 1e-3};
  return map;
}

TEST(ReversalLead, HalfTheCrossingOfTheOverlapAtTheSlewRate) {
  vm_metering metering{};
  metering.meter_in = OverlappedMap(1.3e-3);
  metering.meter_out = OverlappedMap(1.2e-3);
  metering.meter_out_bias_m = 0.1e-3;
  // (1.3 + 1.2 + 0.1) mm / 2 at 8 mm/s.
  EXPECT_TRUE(testing::IsNearRelative(ReversalLead_s(metering, 8e-3), 2.6e-3 / 2 / 8e-3, 1e-12, "lead [s]"));
  EXPECT_EQ(ReversalLead_s(metering, 0.0), 0.0);
  EXPECT_EQ(ReversalLead_s(metering, -8e-3), 0.0);
  EXPECT_EQ(ReversalLead_s(metering, NAN), 0.0);
  // Maps that pass flow from a zero opening: nothing to cross.
  metering.meter_in.c[4] = metering.meter_out.c[4] = 0;
  metering.meter_in.spool_min_m = metering.meter_out.spool_min_m = 0;
  metering.meter_out_bias_m = 0;
  EXPECT_EQ(ReversalLead_s(metering, 8e-3), 0.0);
}

}  // namespace
}  // namespace valvemap

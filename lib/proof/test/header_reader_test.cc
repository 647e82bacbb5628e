// The generated header read back: exactly the structs it was written from (export/c_header.h
// prints %.17g, which round-trips every double), and file:line:column for a broken one.
#include "proof/header_reader.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "export/c_header.h"
#include "proof/test/loop_fixture.h"

namespace valvemap::proof {
namespace {

std::vector<double> Values(const vm_valve_map& m) {
  const std::array<double, 14> values = ValveMapValues(m);
  return {values.begin(), values.end()};
}

std::vector<double> Values(const vm_spool_controller& s) {
  return {s.a[0][0],
          s.a[0][1],
          s.a[1][0],
          s.a[1][1],
          s.b[0],
          s.b[1],
          s.c[0],
          s.c[1],
          s.proportional_V_per_m,
          s.integral_V_per_m_s,
          s.period_s,
          s.voltage_min_V,
          s.voltage_max_V,
          s.command_limit_m};
}

std::vector<double> Values(const vm_zone& z) {
  std::vector<double> v = {static_cast<double>(z.empty), static_cast<double>(z.ring_total)};
  for (int i = 0; i < VM_ZONE_MAX_RINGS; ++i) v.push_back(z.ring_start[i]), v.push_back(z.ring_count[i]);
  for (int i = 0; i < VM_ZONE_MAX_VERTICES; ++i) v.push_back(z.dp_Pa[i]), v.push_back(z.q_m3_per_s[i]);
  for (double r : {z.rect_dp_min_Pa, z.rect_dp_max_Pa, z.rect_q_min_m3_per_s, z.rect_q_max_m3_per_s}) v.push_back(r);
  return v;
}

// The thesis's optimized map (irrational-looking coefficients), a two-ring zone with a rectangle,
// the meter-out edge's own map, and the MRC designed on the thesis's corners with the integrator:
// every member of every struct comes back bit for bit.
TEST(HeaderReader, ReadsBackExactlyWhatExportWrote) {
  const testing::ScratchDir dir("valvemap_header_reader_test");
  const LoopDocuments documents =
      testing::WriteLoopDocuments(dir, testing::ExactMap(testing::ExactMapRig()), testing::ThesisCornerDesign(true));
  Expected<ControllerParameters> controller = ReadControllerParameters(documents.controller_path);
  ASSERT_TRUE(controller.has_value());
  ModifiedOrifice model;
  model.c = {2.0661e-11, 6.7309e-11, -11598.0, 6.313e-4, 3.0e-3, -12785.0};
  model.domain = {1.4e-3, 2.6e-3, 0.5e6, 6.2e6, 1.0 / 3.0 * 1e-4, 6e-4};
  ExportZone zone;
  zone.empty = false;
  zone.polygons = {{{1e6, 1e-4}, {3e6, 1.1e-4}, {2.5e6, 3.3e-4}}, {{4e6, 2e-5}, {6e6, 2e-5}, {6e6, 4e-5}, {4e6, 4e-5}}};
  zone.rectangle = std::array<double, 4>{1.2e6, 1.05e-4, 2.4e6, 2.9e-4};
  Expected<RuntimeParameters> written = MakeRuntimeParameters(model, zone, *controller, 1.5e-4);
  ASSERT_TRUE(written.has_value());
  // The meter-out edge's own map (valvemap export --meter-out), other coefficients and domain.
  ModifiedOrifice meter_out = model;
  meter_out.c[3] = 5.1e-4;
  meter_out.c[4] = 2.3e-3;
  meter_out.branch = OrificeBranch::kNegative;
  meter_out.domain = {1.3e-3, 2.7e-3, 0.4e6, 5.9e6, 2.0 / 3.0 * 1e-5, 5.5e-4};
  ASSERT_TRUE(SetMeterOutMap(meter_out, &*written).has_value());
  ASSERT_NE(Values(written->metering.meter_out), Values(written->metering.meter_in));
  written->reversal_lead_s = 0.17708322757986933;  // a lead of 17 significant digits
  const std::string header = CHeaderText(*written, "valve", {{"tool", "test"}});
  Expected<RuntimeParameters> read = ParseExportedHeader(header, "valve_params.h");
  ASSERT_TRUE(read.has_value()) << read.error().message;
  EXPECT_EQ(Values(read->map), Values(written->map));
  EXPECT_EQ(Values(read->metering.meter_in), Values(written->metering.meter_in));
  EXPECT_EQ(Values(read->metering.meter_out), Values(written->metering.meter_out));
  EXPECT_EQ(read->metering.meter_out_bias_m, written->metering.meter_out_bias_m);
  EXPECT_EQ(read->first_order.gain_Pa05_per_m2, written->first_order.gain_Pa05_per_m2);
  EXPECT_EQ(read->first_order.period_s, written->first_order.period_s);
  EXPECT_EQ(read->monotone_branch_cut, written->monotone_branch_cut);
  ASSERT_TRUE(read->zone && read->spool_controller);
  EXPECT_EQ(Values(*read->zone), Values(*written->zone));
  EXPECT_EQ(Values(*read->spool_controller), Values(*written->spool_controller));
  EXPECT_GT(written->preview_s, 0.0);
  EXPECT_EQ(read->preview_s, written->preview_s);
  EXPECT_EQ(read->reversal_lead_s, written->reversal_lead_s);
  EXPECT_FALSE(read->zone_meter_out.has_value());  // none exported: the meter-in zone serves both
}

// The meter-out map's own zone (export --meter-out-zone) comes back bit for bit beside the
// meter-in one.
TEST(HeaderReader, ReadsBackTheMeterOutZone) {
  ModifiedOrifice model;
  model.c = {2.0661e-11, 6.7309e-11, -11598.0, 6.313e-4, 3.0e-3, -12785.0};
  model.domain = {1.4e-3, 2.6e-3, 0.5e6, 6.2e6, 1.0 / 3.0 * 1e-4, 6e-4};
  ExportZone zone;
  zone.empty = false;
  zone.polygons = {{{1e6, 1e-4}, {3e6, 1.1e-4}, {2.5e6, 3.3e-4}}};
  ExportZone meter_out;
  meter_out.empty = false;
  meter_out.polygons = {{{3.1e6, 2e-5}, {6.7e6, 2.3e-5}, {6.1e6, 9.7e-5}, {2.9e6, 8.1e-5}}};
  meter_out.rectangle = std::array<double, 4>{3.3e6, 2.6e-5, 5.9e6, 7.7e-5};
  Expected<RuntimeParameters> written = MakeRuntimeParameters(model, zone, std::nullopt, 0.0);
  ASSERT_TRUE(written.has_value());
  SetMeterOutZone(meter_out, &*written);
  const std::string header = CHeaderText(*written, "valve", {{"tool", "test"}});
  EXPECT_NE(header.find("#define VALVE_HAS_ZONE_METER_OUT 1"), std::string::npos);
  Expected<RuntimeParameters> read = ParseExportedHeader(header, "valve_params.h");
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_TRUE(read->zone && read->zone_meter_out);
  EXPECT_EQ(Values(*read->zone), Values(*written->zone));
  EXPECT_EQ(Values(*read->zone_meter_out), Values(*written->zone_meter_out));
  EXPECT_EQ(read->zone_meter_out->ring_count[0], 4);
  EXPECT_EQ(read->zone_meter_out->rect_q_max_m3_per_s, 7.7e-5);
}

TEST(HeaderReader, BrokenHeaderNamesLineAndColumn) {
  const std::string text =
      "/* header */\n#define VALVE_HAS_ZONE 0\nstatic const vm_valve_map valve_map =\n    {{1.0, 2.0, x3,";
  Expected<RuntimeParameters> read = ParseExportedHeader(text, "h.h");
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message, "h.h:4:17: expected a finite number or \"{\", found \"x3\"");
  Expected<RuntimeParameters> short_map =
      ParseExportedHeader("static const vm_valve_map valve_map = {1.0, 2.0};\n", "h.h");
  ASSERT_FALSE(short_map.has_value());
  EXPECT_EQ(short_map.error().message, "h.h:1:39: expected 14 numbers in the vm_valve_map initializer, found 2");
  Expected<RuntimeParameters> none = ParseExportedHeader("int x;\n", "h.h");
  ASSERT_FALSE(none.has_value());
  EXPECT_EQ(none.error().message,
            "h.h: expected the declarations <prefix>_map and <prefix>_metering (a valvemap export header)");
}

// The zone's counts are int32_t members: a number that is not a whole count in range is bad
// input at the initializer, not an undefined conversion (UBSan float-cast-overflow on 1e300).
TEST(HeaderReader, ZoneCountsMustBeWholeNumbersInRange) {
  std::string metering;
  for (int i = 0; i < 29; ++i) metering += (i ? ", " : "") + std::string("0");
  const auto header = [&](const std::string& zone) {
    return "static const vm_valve_map v_map = {0, 0, 0, 0, 0, 0, 0, 0.004, {0, 0.004, 0, 1e7, 0, 1e-3}};\n"
           "static const vm_metering v_metering = {" +
           metering + "};\n" + zone + "\n";
  };
  const std::string good = "static const vm_zone v_zone = {0, 1, {0}, {3}, {1, 2, 3}, {1, 2, 3}, 0, 1, 0, 1};";
  Expected<RuntimeParameters> read = ParseExportedHeader(header(good), "h.h");
  ASSERT_TRUE(read.has_value()) << read.error().message;
  ASSERT_TRUE(read->zone.has_value());
  EXPECT_EQ(read->zone->ring_total, 1);
  EXPECT_EQ(read->zone->ring_count[0], 3);
  const std::pair<std::string, std::string> bad[] = {
      {"{1e300, 1, {0}, {3}, {1, 2, 3}, {1, 2, 3}, 0, 1, 0, 1}", "expected empty 0 or 1"},
      {"{0, 1.5, {0}, {3}, {1, 2, 3}, {1, 2, 3}, 0, 1, 0, 1}", "expected 0..8 rings"},
      {"{0, 1, {3e9}, {3}, {1, 2, 3}, {1, 2, 3}, 0, 1, 0, 1}", "expected ring starts and counts 0..256"},
      {"{0, 1, {0}, {-1}, {1, 2, 3}, {1, 2, 3}, 0, 1, 0, 1}", "expected ring starts and counts 0..256"},
      {"{0, 1, {0}, {3}, {1, {2}, 3}, {1, 2, 3}, 0, 1, 0, 1}", "expected vertex numbers"},
      {"{0, 1, {0}, {3}, {1, 2, 3}, {1, 2, 3}, {0}, 1, 0, 1}", "expected 4 rectangle numbers"},
  };
  for (const auto& [zone, expected] : bad) {
    Expected<RuntimeParameters> error =
        ParseExportedHeader(header("static const vm_zone v_zone = " + zone + ";"), "h.h");
    ASSERT_FALSE(error.has_value()) << zone;
    EXPECT_EQ(error.error().message, "h.h:3:31: " + expected + " in the vm_zone initializer") << zone;
  }
}

// Braces nested deeper than any header of ours are bad input at the brace too deep, not a stack
// overflow of the recursive initializer parser.
TEST(HeaderReader, BracesBeyondSixteenLevelsAreBadInput) {
  const std::string deep = "static const vm_valve_map v_map = " + std::string(300000, '{');
  Expected<RuntimeParameters> read = ParseExportedHeader(deep, "h.h");
  ASSERT_FALSE(read.has_value());
  EXPECT_EQ(read.error().message, "h.h:1:51: expected at most 16 nested braces, found \"{\"");
}

}  // namespace
}  // namespace valvemap::proof

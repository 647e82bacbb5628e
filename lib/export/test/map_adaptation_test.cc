// The online map update's export settings (export/map_adaptation.h): defaults as documented,
// each range check's message, the fraction parser, and the header's structs.
#include "export/map_adaptation.h"

#include <gtest/gtest.h>

#include "export/c_header.h"
#include "export/runtime_parameters.h"
#include "orifice/thesis_coefficients.h"

namespace valvemap {
namespace {

TEST(MapAdaptationOptions, DefaultsAreTheDocumentedOnesAndValid) {
  const MapAdaptationOptions o;
  EXPECT_TRUE(o.Validate().has_value());
  const vm_map_update_config c = o.Config();
  EXPECT_EQ(c.bound, 0.2);
  EXPECT_EQ(c.forgetting, 1.0);
  EXPECT_EQ(c.covariance_initial, 1e-4);
  EXPECT_EQ(c.covariance_max, 1.0);
  EXPECT_EQ(c.common_drift, 1e-4);
  const vm_steady_flow_gate g = o.Gate();
  EXPECT_EQ(g.window_s, 0.05);
  EXPECT_EQ(g.tolerance, 0.05);
}

TEST(MapAdaptationOptions, EachValueOutOfRangeNamesItsFlag) {
  const auto message = [](auto change) {
    MapAdaptationOptions o;
    change(o);
    const Expected<void> valid = o.Validate();
    EXPECT_FALSE(valid.has_value());
    EXPECT_EQ(valid.error().kind, Error::Kind::kUsage);
    return valid ? std::string() : valid.error().message;
  };
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.bound = 1.0; }),
            "--adapt-bound: expected a fraction in (0, 1), e.g. 20%");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.forgetting = 0.0; }), "--forgetting: expected a factor in (0, 1]");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.covariance_initial = -1.0; }),
            "--covariance-initial: expected a positive number");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.covariance_max = 3e-4; }),
            "--covariance-max: expected at least 4 x --covariance-initial");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.common_drift = -1e-9; }),
            "--common-drift: expected a variance >= 0");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.steady_window_s = 0.0; }),
            "--steady-window-s: expected a positive time");
  EXPECT_EQ(message([](MapAdaptationOptions& o) { o.steady_tolerance = 1.0; }),
            "--steady-tolerance: expected a fraction in (0, 1)");
}

TEST(ParseFraction, PercentagesAndFractions) {
  EXPECT_EQ(*ParseFraction("20%", "--adapt-bound"), 0.2);
  EXPECT_EQ(*ParseFraction("0.15", "--adapt-bound"), 0.15);
  for (const std::string text : {"", "%", "twenty", "20 %", "0.2x"}) {
    const Expected<double> parsed = ParseFraction(text, "--adapt-bound");
    ASSERT_FALSE(parsed.has_value()) << text;
    EXPECT_EQ(parsed.error().message,
              "--adapt-bound: expected a fraction (0.2) or a percentage (20%), got \"" + text + "\"");
  }
}

TEST(MapAdaptationHeader, HoldsTheSettingsOnlyWhenAsked) {
  ModifiedOrifice model;
  model.c = thesis::kOptimizedCoefficients;
  model.domain = {0.0, 4e-3, 0.5e6, 7e6, 0.0, 6e-4};
  Expected<RuntimeParameters> p = MakeRuntimeParameters(model, std::nullopt, std::nullopt, 0.0);
  ASSERT_TRUE(p.has_value());
  const nlohmann::json provenance = {{"tool", "test"}, {"version", "0"}, {"date", "0"}};
  const std::string without = CHeaderText(*p, "valve", provenance);
  EXPECT_NE(without.find("#define VALVE_HAS_MAP_UPDATE 0\n"), std::string::npos);
  EXPECT_EQ(without.find("valve_map_update_config"), std::string::npos);
  MapAdaptationOptions o;
  o.bound = 0.15;
  o.steady_window_s = 0.08;
  p->map_update = o.Config();
  p->steady_flow = o.Gate();
  const std::string with = CHeaderText(*p, "valve", provenance);
  EXPECT_NE(with.find("#define VALVE_HAS_MAP_UPDATE 1\n"), std::string::npos);
  EXPECT_NE(with.find("static const vm_map_update_config valve_map_update_config = {1.0, "
                      "0.14999999999999999, 0.0001, 1.0, 0.0001};\n"),
            std::string::npos);
  EXPECT_NE(with.find("static const vm_steady_flow_gate valve_steady_flow_gate = {0.080000000000000002, "
                      "0.050000000000000003}; /* window [s], tolerance */\n"),
            std::string::npos);
}

}  // namespace
}  // namespace valvemap

// Reading valvemap/arm/1: the fields the controller needs, and bad documents named field by field.
#include "kinematics/arm_document.h"

#include <gtest/gtest.h>

namespace valvemap {
namespace {

nlohmann::ordered_json Good() {
  return {{"schema", "valvemap/arm/1"}, {"l_bc_m", 0.304},           {"l_ac_m", 0.35},           {"lvdt_zero_m", 0.339},
          {"angle_offset_rad", 0.165},  {"range_rad", {-0.32, 0.5}}, {"piston_area_m2", 1.14e-3}};
}

TEST(ArmDocument, ReadsTheFittedFields) {
  Expected<ArmDocument> arm = ArmFromDocument(Good(), "arm.json");
  ASSERT_TRUE(arm.has_value());
  EXPECT_EQ(arm->l_bc_m, 0.304);
  EXPECT_EQ(arm->l_ac_m, 0.35);
  EXPECT_EQ(arm->angle_offset_rad, 0.165);
  EXPECT_EQ(arm->theta_min_rad, -0.32);
  EXPECT_EQ(arm->theta_max_rad, 0.5);
  EXPECT_EQ(arm->piston_area_m2, 1.14e-3);
  EXPECT_FALSE(arm->rod_area_m2.has_value());
}

TEST(ArmDocument, BadFieldsAreNamed) {
  nlohmann::ordered_json missing = Good();
  missing.erase("l_ac_m");
  EXPECT_EQ(ArmFromDocument(missing, "arm.json").error().message, "arm.json: l_ac_m: expected a positive number");
  nlohmann::ordered_json negative = Good();
  negative["piston_area_m2"] = -1.0;
  EXPECT_EQ(ArmFromDocument(negative, "arm.json").error().message,
            "arm.json: piston_area_m2: expected a positive number");
  nlohmann::ordered_json empty_range = Good();
  empty_range["range_rad"] = {0.5, 0.5};
  EXPECT_EQ(ArmFromDocument(empty_range, "arm.json").error().message,
            "arm.json: range_rad: expected [min, max] with min < max (rad)");
  nlohmann::ordered_json text_offset = Good();
  text_offset["angle_offset_rad"] = "9 deg";
  EXPECT_EQ(ArmFromDocument(text_offset, "arm.json").error().message,
            "arm.json: angle_offset_rad: expected a finite number");
}

}  // namespace
}  // namespace valvemap

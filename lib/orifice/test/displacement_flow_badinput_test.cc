// Bad input of the flow from displacement, messages pinned (lines and columns 1-based, counted
// from the texts below).
#include <gtest/gtest.h>

#include "log/csv_reader.h"
#include "orifice/displacement_flow.h"

namespace valvemap {
namespace {

Error UseFlowError(const std::string& text, const DisplacementFlowOptions& options = {}) {
  std::vector<std::string> warnings;
  auto recording = ParseRecording(text, "run.csv", ReadOptions{}, &warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  std::vector<Recording> runs = {*recording};
  auto flows = UseDisplacementFlow(&runs, options, &warnings);
  EXPECT_FALSE(flows.has_value());
  return flows ? Error{} : flows.error();
}

// A cylinder moving 0.1 mm a sample, 10 samples.
std::string Moving(const std::string& metadata) {
  std::string text = metadata + "t [s],x [mm],dp [MPa],cyl [mm]\n";
  for (int k = 0; k < 10; ++k) {
    text += std::to_string(0.01 * k) + ",1,3," + std::to_string(0.1 * k) + "\n";
  }
  return text;
}

TEST(DisplacementFlowBadInput, MissingAreaNamesBothWaysToGiveIt) {
  const Error error = UseFlowError(Moving(""));
  EXPECT_EQ(error.kind, Error::Kind::kBadInput);
  EXPECT_EQ(error.message,
            "run.csv: no piston area for the flow from displacement: give --piston-area-m2 A or "
            "the metadata line '# piston_area_m2: A' (or '# piston area: A UNIT', any area unit)");
}

TEST(DisplacementFlowBadInput, PortBWithoutARodArea) {
  DisplacementFlowOptions options;
  options.port_side = CylinderSide::kRod;  // a B-port edge (fit --edge PB or BT)
  const Error error = UseFlowError(Moving("# piston_area_m2: 0.001\n"), options);
  EXPECT_EQ(error.kind, Error::Kind::kBadInput);
  EXPECT_EQ(error.message,
            "run.csv: no rod-side area for the flow at port B from displacement: give "
            "--rod-area-m2 A or the metadata line '# rod_area_m2: A' (or '# rod area: A UNIT', "
            "any area unit)");
}

TEST(DisplacementFlowBadInput, AreaInAUnitThatIsNoArea) {
  const Error error = UseFlowError(Moving("# piston area: 1.77 psi\n"));
  EXPECT_EQ(error.kind, Error::Kind::kBadInput);
  EXPECT_EQ(error.message,
            "run.csv: metadata 'piston area': expected an area > 0 with an area unit (m^2, cm^2, "
            "mm^2, in^2), got '1.77 psi'");
}

// The reader refuses a time axis that goes back ("time not strictly increasing"); a recording
// made in memory (no source positions) gets the data row.
TEST(DisplacementFlowBadInput, NonMonotonicTimeAtItsRow) {
  Recording recording;
  recording.source = "run.csv";
  recording.rows = 6;
  recording.metadata.push_back({"piston_area_m2", "piston_area_m2", "0.00114", 0.00114, {}});
  recording.columns.push_back(
      {"t [s]", "t", "s", SiUnit(Quantity::kTime), Role::kTime, {0.0, 0.01, 0.02, 0.015, 0.04, 0.05}, 0, ""});
  recording.columns.push_back({"cyl [mm]",
                               "cyl",
                               "mm",
                               SiUnit(Quantity::kLength),
                               Role::kCylinder,
                               {0.0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4},
                               1,
                               ""});
  std::vector<Recording> runs = {recording};
  std::vector<std::string> warnings;
  auto flows = UseDisplacementFlow(&runs, {}, &warnings);
  ASSERT_FALSE(flows.has_value());
  EXPECT_EQ(flows.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(flows.error().message, "run.csv: data row 4: expected increasing time, got t = 0.015 s after t = 0.02 s");
}

TEST(DisplacementFlowBadInput, FlatPosition) {
  std::string text = "# piston_area_m2: 0.00114\nt [s],x [mm],dp [MPa],cyl [mm]\n";
  for (int k = 0; k < 20; ++k) text += std::to_string(0.01 * k) + ",1,3,12.5\n";
  const Error error = UseFlowError(text);
  EXPECT_EQ(error.kind, Error::Kind::kBadInput);
  EXPECT_EQ(error.message,
            "run.csv: column 'cyl [mm]': expected the position to move, it spans 0 mm, within 10 x "
            "its noise 0 mm");
}

TEST(DisplacementFlowBadInput, TooFewSamplesForTheWindow) {
  DisplacementFlowOptions options;
  options.velocity_window_s = 0.5;
  const Error error = UseFlowError(Moving("# piston_area_m2: 0.00114\n"), options);
  EXPECT_EQ(error.kind, Error::Kind::kBadInput);
  EXPECT_EQ(error.message,
            "run.csv: column 'cyl [mm]': expected at least 51 samples for a 0.5 s velocity "
            "window, got 10");
}

TEST(DisplacementFlowBadInput, NoCylinderColumn) {
  const Error error = UseFlowError("# piston_area_m2: 0.00114\nt [s],x [mm],dp [MPa]\n0,1,3\n0.01,1,3\n");
  EXPECT_EQ(error.message,
            "run.csv: expected a cylinder position column (role cyl) and a time column (role t) "
            "for the flow from displacement");
}

TEST(DisplacementFlowBadInput, NegativeAreaOption) {
  DisplacementFlowOptions options;
  options.areas.piston_area_m2 = -1.0;
  const Error error = UseFlowError(Moving(""), options);
  EXPECT_EQ(error.kind, Error::Kind::kUsage);
  EXPECT_EQ(error.message, "--piston-area-m2: expected an area > 0 m^2, got -1");
}

}  // namespace
}  // namespace valvemap

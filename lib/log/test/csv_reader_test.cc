#include "log/csv_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "large_recording.h"
#include "log/csv_writer.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// Unit conversion is one multiply and one add in double: a few ulp.
constexpr double kConversionTolerance = 1e-15;
// The log-ingestion acceptance: a file written in psi / L/min / mm reads back to SI within 1e-12 relative.
constexpr double kRoundTripTolerance = 1e-12;

struct Parsed {
  Recording recording;
  std::vector<std::string> warnings;
};

Parsed ParseOk(std::string_view text, const ReadOptions& options = {}) {
  Parsed parsed;
  Expected<Recording> recording = ParseRecording(text, "run.csv", options, &parsed.warnings);
  EXPECT_TRUE(recording.has_value()) << recording.error().message;
  if (recording) parsed.recording = std::move(*recording);
  return parsed;
}

// Over 1 MiB of rows the reader parses two halves on two threads; the recording is what one
// pass over the file gives: every kept row's values and source position, skipped lines and
// dropped rows in both halves, a row at the start of the second half with its own layout.
TEST(ParseRecording, LargeFileReadsEveryRowWithItsSourcePosition) {
  std::string text = testing::LargeRecording();
  testing::SetLargeRow(&text, 20000, "               ");  // blank line (first half)
  testing::SetLargeRow(&text, 30000, "0030000,       ");  // empty cell: dropped (first half)
  testing::SetLargeRow(&text, 50001, " 050001,0100002");  // the second half's first row, t at column 2
  testing::SetLargeRow(&text, 60000, "# a comment    ");  // comment (second half)
  testing::SetLargeRow(&text, 80000, "0080000,nan    ");  // NaN cell: dropped (second half)
  const Parsed p = ParseOk(text);
  const Recording& r = p.recording;
  ASSERT_EQ(r.rows, testing::kLargeRows - 4);
  EXPECT_EQ(r.dropped_rows, 2u);
  EXPECT_EQ(p.warnings,
            std::vector<std::string>{"run.csv: dropped 2 rows with an empty or NaN cell (first at line 30002)"});
  // A run of consecutive lines from the first row and after each skipped line (4), the halves'
  // meeting none: as one pass records them.
  EXPECT_EQ(r.line_runs.size(), 5u);
  const Column& t = *r.Find(Role::kTime);
  const Column& x = *r.Find(Role::kSpool);
  std::size_t row = 0;
  for (std::size_t k = 0; k < testing::kLargeRows; ++k) {
    if (k == 20000 || k == 30000 || k == 60000 || k == 80000) continue;
    ASSERT_EQ(t.values[row], static_cast<double>(k)) << k;
    ASSERT_TRUE(IsNearRelative(x.values[row], 2e-3 * static_cast<double>(k), kConversionTolerance)) << k;
    const SourcePosition at_t = r.Locate(row, t), at_x = r.Locate(row, x);
    ASSERT_EQ(at_t.line, static_cast<long>(k) + 2) << k;
    ASSERT_EQ(at_t.column, k == 50001 ? 2 : 1) << k;
    ASSERT_EQ(at_x.line, static_cast<long>(k) + 2) << k;
    ASSERT_EQ(at_x.column, 9) << k;
    ++row;
  }
}

TEST(ParseRecording, ReadsHeaderUnitsAndRowsIntoSi) {
  const Parsed p = ParseOk(
      "t [s],x [mm],dP (psi),q [L/min]\n"
      "0,0.5,100,6\n"
      "0.001,1.0,200,12\n");
  const Recording& r = p.recording;
  EXPECT_TRUE(p.warnings.empty());
  ASSERT_EQ(r.rows, 2u);
  ASSERT_EQ(r.columns.size(), 4u);
  EXPECT_EQ(r.columns[2].header, "dP (psi)");
  EXPECT_EQ(r.columns[2].name, "dP");
  EXPECT_EQ(r.columns[2].unit_text, "psi");
  EXPECT_EQ(r.columns[2].role, Role::kPressureDrop);
  EXPECT_TRUE(IsNearRelative(r.Values(Role::kSpool)[1], 1e-3, kConversionTolerance, "x [m]"));
  EXPECT_TRUE(IsNearRelative(r.Values(Role::kPressureDrop)[0], 689475.7293168361, kConversionTolerance, "dp [Pa]"));
  EXPECT_TRUE(IsNearRelative(r.Values(Role::kFlow)[1], 2e-4, kConversionTolerance, "q [m^3/s]"));
  EXPECT_EQ(r.Values(Role::kTime)[1], 0.001);
  EXPECT_FALSE(r.Has(Role::kSupply));
  EXPECT_TRUE(r.Values(Role::kSupply).empty());
}

TEST(ParseRecording, DetectsSemicolonAndTabDelimiters) {
  for (const std::string delimiter : {";", "\t", ","}) {
    const Parsed p = ParseOk("t [s]" + delimiter + "x [mm]\n0" + delimiter + "2\n1" + delimiter + "3\n");
    ASSERT_EQ(p.recording.columns.size(), 2u) << "delimiter '" << delimiter << "'";
    EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSpool)[1], 3e-3, kConversionTolerance));
  }
}

TEST(ParseRecording, AcceptsCrlfByteOrderMarkUtf8DegreesQuotesAndBlankLines) {
  const Parsed p = ParseOk(
      "\xEF\xBB\xBF# rig: bench 2\r\n"
      "\"time [ms]\";\"T [°C]\";\"theta [°]\"\r\n"
      "\r\n"
      "0;40;90\r\n"
      "# operator paused here\r\n"
      "+10;\"-5\";1.8e2\r\n");
  const Recording& r = p.recording;
  ASSERT_EQ(r.rows, 2u);
  EXPECT_EQ(r.columns[1].header, "T [°C]");
  EXPECT_EQ(r.columns[1].role, Role::kTemperature);
  EXPECT_EQ(r.columns[1].unit.symbol, "°C");
  EXPECT_EQ(r.Values(Role::kTemperature)[1], -5.0);
  EXPECT_TRUE(IsNearRelative(r.Values(Role::kTime)[1], 0.01, kConversionTolerance, "t [s]"));
  EXPECT_TRUE(IsNearRelative(r.Values(Role::kAngle)[1], 3.141592653589793, kConversionTolerance, "theta [rad]"));
  ASSERT_EQ(r.metadata.size(), 1u);
  EXPECT_EQ(r.metadata[0].text, "bench 2");
}

TEST(ParseRecording, ConvertsTemperaturesWithOffsetsToDegC) {
  const Parsed kelvin = ParseOk("t,temp [K]\n0,313.15\n");
  EXPECT_TRUE(IsNearRelative(kelvin.recording.Values(Role::kTemperature)[0], 40.0, kConversionTolerance));
  const Parsed fahrenheit = ParseOk("t,temp (degF)\n0,104\n");
  EXPECT_TRUE(IsNearRelative(fahrenheit.recording.Values(Role::kTemperature)[0], 40.0, kConversionTolerance));
}

TEST(ParseRecording, ReadsEveryMetadataLineForm) {
  const Parsed p = ParseOk(
      "# valvemap example recording\n"
      "# supply pressure: 650 psi\n"
      "# Tank-Pressure: 2 [bar]\n"
      "#oil temperature (degC): 40\n"
      "# orifice count: 4\n"
      "# rig: bench 2 (west hall)\n"
      "# date: 2026-12-12\n"
      "# started: 12:30\n"
      "# relief: 3 bar gauge\n"
      "# pump speed: 1450 rpm\n"
      "t [s],x [mm]\n0,1\n");
  const Recording& r = p.recording;
  ASSERT_EQ(r.comments.size(), 1u);
  EXPECT_EQ(r.comments[0], "valvemap example recording");
  ASSERT_EQ(r.metadata.size(), 9u);

  // "<number> <unit>": 650 psi = 4.4816e6 Pa.
  const MetadataEntry* supply = r.FindMetadata("supply_pressure");
  ASSERT_NE(supply, nullptr);
  EXPECT_EQ(supply->raw_key, "supply pressure");
  EXPECT_EQ(supply->text, "650 psi");
  ASSERT_TRUE(supply->unit.has_value());
  EXPECT_EQ(supply->unit->symbol, "psi");
  EXPECT_TRUE(IsNearRelative(*supply->value, 650 * 6894.757293168361, kConversionTolerance));
  // "<number> [unit]", key with capitals and a dash.
  EXPECT_TRUE(IsNearRelative(*r.MetadataValue("tank_pressure"), 2e5, kConversionTolerance));
  // Unit in the key.
  const MetadataEntry* oil = r.FindMetadata("oil_temperature");
  ASSERT_NE(oil, nullptr);
  EXPECT_EQ(oil->raw_key, "oil temperature (degC)");
  EXPECT_EQ(oil->unit->quantity, Quantity::kTemperature);
  EXPECT_EQ(*oil->value, 40.0);
  // A bare number: dimensionless, no unit.
  EXPECT_EQ(r.MetadataValue("orifice_count"), 4.0);
  EXPECT_FALSE(r.FindMetadata("orifice_count")->unit.has_value());
  // Text values: words, dates, times of day, a number with more than one word after it.
  EXPECT_EQ(r.FindMetadata("rig")->text, "bench 2 (west hall)");
  EXPECT_FALSE(r.MetadataValue("rig").has_value());
  EXPECT_FALSE(r.MetadataValue("date").has_value());
  EXPECT_EQ(r.FindMetadata("started")->text, "12:30");
  EXPECT_FALSE(r.MetadataValue("started").has_value());
  EXPECT_FALSE(r.MetadataValue("relief").has_value());
  // A number with an unknown unit stays text and is warned about.
  EXPECT_FALSE(r.MetadataValue("pump_speed").has_value());
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0], "run.csv:10: metadata \"pump speed\": unknown unit \"rpm\"; kept as text");
  EXPECT_EQ(r.FindMetadata("no_such_key"), nullptr);
  EXPECT_FALSE(r.MetadataValue("no_such_key").has_value());
}

// Piston areas as rigs write them (the flow from displacement reads them): an area unit after
// the number or in the key; 1 in^2 = 645.16 mm^2 exactly.
TEST(CsvReader, AreaMetadataInAnyAreaUnit) {
  std::vector<std::string> warnings;
  auto r =
      ParseRecording("# piston area: 1.77 in^2\n# rod area [cm^2]: 8\nt [s]\n0\n", "run.csv", ReadOptions{}, &warnings);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(r->FindMetadata("piston_area")->unit->quantity, Quantity::kArea);
  EXPECT_TRUE(IsNearRelative(*r->MetadataValue("piston_area"), 1.77 * 645.16e-6, kConversionTolerance));
  EXPECT_TRUE(IsNearRelative(*r->MetadataValue("rod_area"), 8e-4, kConversionTolerance));
}

TEST(ParseRecording, ColumnWithoutUnitIsSiWithOneWarningPerColumn) {
  const Parsed p = ParseOk("t,x,flag\n0,0.001,1\n1,0.002,0\n2,0.003,1\n");
  EXPECT_EQ(p.recording.Values(Role::kSpool)[2], 0.003);
  EXPECT_EQ(p.recording.columns[1].unit.symbol, "m");
  ASSERT_EQ(p.warnings.size(), 3u);
  EXPECT_EQ(p.warnings[0], "run.csv: column \"t\" has no unit; assuming s (SI)");
  EXPECT_EQ(p.warnings[1], "run.csv: column \"x\" has no unit; assuming m (SI)");
  EXPECT_EQ(p.warnings[2], "run.csv: column \"flag\" has no unit and no role; values taken as written");
}

TEST(ParseRecording, DerivesDpFromPortPressuresWhenAbsent) {
  const Parsed p = ParseOk("t [s],p_a [bar],P_B [bar]\n0,100,40\n1,90,45\n");
  const Column* dp = p.recording.Find(Role::kPressureDrop);
  ASSERT_NE(dp, nullptr);
  EXPECT_EQ(dp->header, "dp = p1 - p2");
  EXPECT_EQ(dp->unit.symbol, "Pa");
  EXPECT_TRUE(IsNearRelative(dp->values[0], 60e5, kConversionTolerance, "dp [Pa]"));
  EXPECT_TRUE(IsNearRelative(dp->values[1], 45e5, kConversionTolerance, "dp [Pa]"));
  // A logged dp is kept as it is.
  const Parsed logged = ParseOk("p1 [bar],p2 [bar],dp [bar]\n100,40,59\n");
  EXPECT_EQ(logged.recording.columns.size(), 3u);
  EXPECT_TRUE(IsNearRelative(logged.recording.Values(Role::kPressureDrop)[0], 59e5, kConversionTolerance));
}

TEST(ParseRecording, ColumnOverrideMatchesHeaderWithOrWithoutUnit) {
  const std::string text = "t [s],lvdt2 [mm],spool [mm]\n0,1,2\n";
  for (const std::string header : {"lvdt2 [mm]", "lvdt2"}) {
    ReadOptions options;
    options.column_overrides[Role::kSpool] = header;
    const Parsed p = ParseOk(text, options);
    EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSpool)[0], 1e-3, kConversionTolerance))
        << "--column x=" << header;
    EXPECT_EQ(p.recording.columns[2].role, std::nullopt);  // the alias lost to the override
  }
}

TEST(ParseRecording, ColumnOverrideResolvesAmbiguityAndReassignsAnAliasedColumn) {
  ReadOptions options;
  options.column_overrides[Role::kSpool] = "spool [mm]";
  options.column_overrides[Role::kVoltage] = "x [V]";  // a rig that called its command "x"
  const Parsed p = ParseOk("t [s],x [V],spool [mm]\n0,5,2\n", options);
  EXPECT_EQ(p.recording.Values(Role::kVoltage)[0], 5.0);
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSpool)[0], 2e-3, kConversionTolerance));
}

TEST(ParseRecording, RealRigHeadersNeedNoColumnFlags) {
  ReadOptions options;
  options.required_roles = {Role::kTime, Role::kSpool, Role::kPressureDrop, Role::kFlow};
  const Parsed p = ParseOk(
      "Time [s],LVDT spool [mm],Pressure A [psi],P_B [psi],p_supply [bar],Flow rate [L/min],"
      "Valve command [V],T_oil [degC],Cyl LVDT [mm]\n0,1.5,100,40,210,6,2.5,38,97\n",
      options);
  const std::vector<std::pair<Role, std::string>> expected = {{Role::kTime, "alias \"Time\""},
                                                              {Role::kSpool, "words \"lvdt\", \"spool\""},
                                                              {Role::kPressureA, "words \"pressure\", \"a\""},
                                                              {Role::kPressureB, "alias \"P_B\""},
                                                              {Role::kSupply, "words \"p\", \"supply\""},
                                                              {Role::kFlow, "word \"flow\""},
                                                              {Role::kVoltage, "word \"command\""},
                                                              {Role::kTemperature, "words \"t\", \"oil\""},
                                                              {Role::kCylinder, "words \"cyl\", \"lvdt\""},
                                                              {Role::kPressureDrop, "p1 - p2"}};
  ASSERT_EQ(p.recording.columns.size(), expected.size());
  for (std::size_t c = 0; c < expected.size(); ++c) {
    EXPECT_EQ(p.recording.columns[c].role, expected[c].first) << p.recording.columns[c].header;
    EXPECT_EQ(p.recording.columns[c].role_match, expected[c].second) << p.recording.columns[c].header;
  }
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSpool)[0], 1.5e-3, kConversionTolerance, "x [m]"));
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kPressureDrop)[0], 60 * 6894.757293168361, kConversionTolerance,
                             "dp = p1 - p2 [Pa]"));
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSupply)[0], 210e5, kConversionTolerance, "ps [Pa]"));
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kFlow)[0], 1e-4, kConversionTolerance, "q [m^3/s]"));
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kCylinder)[0], 97e-3, kConversionTolerance, "cyl [m]"));
}

TEST(ParseRecording, ColumnFlagSettlesAHeaderNamingTwoRoles) {
  const std::string text = "t [s],Supply pressure A [bar],p1 [bar]\n0,210,100\n";
  ReadOptions supply;
  supply.column_overrides[Role::kSupply] = "Supply pressure A";
  const Parsed as_supply = ParseOk(text, supply);
  EXPECT_TRUE(IsNearRelative(as_supply.recording.Values(Role::kSupply)[0], 210e5, kConversionTolerance));
  EXPECT_EQ(as_supply.recording.columns[1].role_match, "--column");
  EXPECT_TRUE(IsNearRelative(as_supply.recording.Values(Role::kPressureA)[0], 100e5, kConversionTolerance));
  // Giving one of its roles to another header leaves the header the other role.
  ReadOptions port;
  port.column_overrides[Role::kPressureA] = "p1";
  const Parsed as_port = ParseOk(text, port);
  EXPECT_TRUE(IsNearRelative(as_port.recording.Values(Role::kSupply)[0], 210e5, kConversionTolerance));
  EXPECT_EQ(as_port.recording.columns[1].role_match, "words \"supply\", \"pressure\"");
}

TEST(ParseRecording, UnitOverrideReplacesMissingOrWrongUnit) {
  ReadOptions options;
  options.unit_overrides[Role::kFlow] = "lpm";
  options.unit_overrides[Role::kSpool] = "um";
  const Parsed p = ParseOk("t [s],q,x [mm]\n0,60,250\n", options);
  EXPECT_TRUE(p.warnings.empty());  // q's unit is given by --unit, not assumed
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kFlow)[0], 1e-3, kConversionTolerance));
  EXPECT_TRUE(IsNearRelative(p.recording.Values(Role::kSpool)[0], 250e-6, kConversionTolerance));
  EXPECT_EQ(p.recording.columns[2].unit_text, "mm");  // as written, for `valvemap info`
  EXPECT_EQ(p.recording.columns[2].unit.symbol, "um");
}

TEST(ParseRecording, DropsAndCountsRowsWithEmptyOrNanCells) {
  const Parsed p = ParseOk("t [s],x [mm]\n0,1\n1,\n2,nan\n3,NaN\n4,5\n");
  EXPECT_EQ(p.recording.rows, 2u);
  EXPECT_EQ(p.recording.dropped_rows, 3u);
  EXPECT_EQ(p.recording.Values(Role::kTime)[1], 4.0);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0], "run.csv: dropped 3 rows with an empty or NaN cell (first at line 3)");
}

// Source positions (recording.h): counted by hand from the text below, lines and columns
// 1-based, the column that of each number's first character (after spaces and quotes).
TEST(ParseRecording, LocatesEveryValueAtItsLineAndColumn) {
  const std::string padding(300, ' ');  // a step of 300 characters: above the 1-byte range
  const Parsed p = ParseOk(
      "# rig: A\n"                        // line 1
      "t [s],x [mm],p1 [MPa],p2 [MPa]\n"  // line 2
      "0,0.5,3,1\n"                       // line 3: row 0
      "\n"                                // line 4: blank
      "0.1,  \"-0.25\",3.5,1\n"           // line 5: row 1
      "0.2,nan,3,1\n"                     // line 6: dropped (NaN)
      "# pause\n"                         // line 7: comment
      "0.3,0.75," +
      padding +
      "4,1\n"          // line 8: row 2
      "0.4,1,4,2\n");  // line 9: row 3
  const Recording& r = p.recording;
  ASSERT_EQ(r.rows, 4u);
  const Column& x = *r.Find(Role::kSpool);
  const Column& p1 = *r.Find(Role::kPressureA);
  const Column& dp = *r.Find(Role::kPressureDrop);  // derived: located at its p1 cell
  const auto at = [&](std::size_t row, const Column& column) {
    const SourcePosition position = r.Locate(row, column);
    return std::to_string(position.line) + ":" + std::to_string(position.column);
  };
  EXPECT_EQ(at(0, x), "3:3");
  EXPECT_EQ(at(1, x), "5:8");  // "0.1,  \"" is 7 characters
  EXPECT_EQ(at(1, p1), "5:15");
  EXPECT_EQ(at(2, x), "8:5");
  EXPECT_EQ(at(2, p1), "8:310");  // 9 characters, 300 spaces, then the number
  EXPECT_EQ(at(2, dp), "8:310");
  EXPECT_EQ(at(3, *r.Find(Role::kPressureB)), "9:9");
  EXPECT_EQ(r.CellLocation(3, Role::kTime), "run.csv:9:1");
  // A recording made in memory carries no positions: the message names the data row.
  Recording made;
  made.source = "made";
  made.rows = 1;
  made.columns.push_back({"x [m]", "x", "m", Unit{}, Role::kSpool, {0.0}, 0, ""});
  EXPECT_EQ(made.CellLocation(0, Role::kSpool), "made: data row 1");
}

TEST(ParseRecording, RequiredRolesPresentOrDerivedAreAccepted) {
  ReadOptions options;
  options.required_roles = {Role::kSpool, Role::kPressureDrop};
  const Parsed p = ParseOk("x [mm],pa [bar],pb [bar]\n1,10,2\n", options);
  EXPECT_TRUE(p.recording.Has(Role::kPressureDrop));
}

TEST(ReadRecording, RoundTripsAFileWrittenInPsiLitresPerMinuteAndMillimetres) {
  // SI values with no short decimal form in the written units, so the round trip really goes
  // through the conversions: written with 17 significant digits, read back within 1e-12.
  const std::vector<double> t = {0.0, 0.001, 0.002, 0.003};
  const std::vector<double> x = {1.0 / 3.0 * 1e-3, 2.0 / 7.0 * 1e-3, -1.1e-4, 7.77e-3};
  const std::vector<double> dp = {4.4815922405594348e6, 1.0 / 9.0 * 1e7, 12345.678, -2e5};
  const std::vector<double> q = {1.2345678901e-4, 3.3e-5, -2.0 / 3.0 * 1e-4, 1e-6};
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("valvemap_round_trip_" + std::to_string(::getpid()) + ".csv");
  ASSERT_TRUE(WriteRecording(path.string(), {{"supply pressure", "650 psi"}},
                             {{"t", "s", t, 17}, {"x", "mm", x, 17}, {"dp", "psi", dp, 17}, {"q", "L/min", q, 17}})
                  .has_value());
  std::vector<std::string> warnings;
  const Expected<Recording> r = ReadRecording(path.string(), {}, &warnings);
  std::filesystem::remove(path);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(r->rows, t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(r->Values(Role::kTime)[i], t[i]);
    EXPECT_TRUE(IsNearRelative(r->Values(Role::kSpool)[i], x[i], kRoundTripTolerance, "x"));
    EXPECT_TRUE(IsNearRelative(r->Values(Role::kPressureDrop)[i], dp[i], kRoundTripTolerance, "dp"));
    EXPECT_TRUE(IsNearRelative(r->Values(Role::kFlow)[i], q[i], kRoundTripTolerance, "q"));
  }
  EXPECT_TRUE(IsNearRelative(*r->MetadataValue("supply_pressure"), 650 * 6894.757293168361, kRoundTripTolerance));
}

// The bundled recordings, read with the header words as they are: each column keeps the role
// the whole-header aliases alone gave it (RoleFromAlias, the rule before header words were
// read), and the simulator's truth and pilot columns (valvesim) get none.
std::vector<std::filesystem::path> BundledRecordings() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(VALVEMAP_SOURCE_DIR) + "/data")) {
    if (entry.is_regular_file() && entry.path().extension() == ".csv") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ReadRecording, BundledRecordingsKeepTheRolesTheAliasesGave) {
  const std::vector<std::filesystem::path> files = BundledRecordings();
  // 287 valvesim runs (7 static-flow, 126 + 126 low-flow, 11 primary, 3 main-stage, 9 sinusoid,
  // 3 datasheet valve tests, 2 frequency-response chirps), data/example/static_test.csv and the
  // Linköping actuator (data/README.md).
  ASSERT_EQ(files.size(), 289u);
  for (const std::filesystem::path& file : files) {
    std::vector<std::string> warnings;
    const Expected<Recording> r = ReadRecording(file.string(), {}, &warnings);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    for (const Column& column : r->columns) {
      if (column.header == kDerivedDpHeader) continue;  // derived, not read
      EXPECT_EQ(column.role, RoleFromAlias(column.name)) << file << ": " << column.header;
    }
  }
}

TEST(ReadRecording, ValvesimTruthColumnsHaveNoRole) {
  const std::string data = std::string(VALVEMAP_SOURCE_DIR) + "/data/";
  for (const std::string file : {"sim-lowflow/low-flow_x0.2mm_ps3.44MPa.csv", "sim-primary/primary-step_3V.csv"}) {
    std::vector<std::string> warnings;
    const Expected<Recording> r = ReadRecording(data + file, {}, &warnings);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    std::size_t truths = 0;
    for (const Column& column : r->columns) {
      const bool truth = column.name.ends_with("_true") || column.name == "dp_pilot";
      truths += truth ? 1 : 0;
      EXPECT_EQ(column.role.has_value(), !truth) << file << ": " << column.header;
    }
    // low-flow: x, dp, p1, p2, q and q_valve truths; primary-step: dp_pilot, its truth and x's.
    EXPECT_EQ(truths, file.starts_with("sim-lowflow") ? 6u : 3u) << file;
  }
}

TEST(ParseRoleAssignments, ParsesRoleEqualsValue) {
  const auto parsed = ParseRoleAssignments({"x=lvdt2 [mm]", "q=flow"});
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->at(Role::kSpool), "lvdt2 [mm]");
  EXPECT_EQ(parsed->at(Role::kFlow), "flow");
}

}  // namespace
}  // namespace valvemap

// Every bad-input and bad-option case of the CSV reader, with its exact message (the log-ingestion acceptance).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "large_recording.h"
#include "log/csv_reader.h"

namespace valvemap {
namespace {

Error ParseError(std::string_view text, const ReadOptions& options = {}) {
  std::vector<std::string> warnings;
  Expected<Recording> recording = ParseRecording(text, "run.csv", options, &warnings);
  EXPECT_FALSE(recording.has_value()) << "parsed although bad";
  return recording ? Error{} : recording.error();
}

void ExpectBadInput(std::string_view text, const std::string& message, const ReadOptions& options = {}) {
  const Error error = ParseError(text, options);
  EXPECT_EQ(error.kind, Error::Kind::kBadInput) << message;
  EXPECT_EQ(error.message, message);
}

void ExpectUsage(std::string_view text, const std::string& message, const ReadOptions& options) {
  const Error error = ParseError(text, options);
  EXPECT_EQ(error.kind, Error::Kind::kUsage) << message;
  EXPECT_EQ(error.message, message);
}

TEST(CsvReaderBadInput, UnparseableCell) {
  ExpectBadInput("t [s],x [mm]\n0,1\n1,abc\n", "run.csv:3:3: expected a number, got \"abc\"");
  ExpectBadInput("t [s];x [mm]\n0;  1.2.3\n", "run.csv:2:5: expected a number, got \"1.2.3\"");
  ExpectBadInput("t [s],x [mm]\n0,inf\n", "run.csv:2:3: expected a number, got \"inf\"");
  ExpectBadInput("t [s],x [mm]\n0,+-1\n", "run.csv:2:3: expected a number, got \"+-1\"");
  // The column counts characters: "°" is one.
  ExpectBadInput("T [°C],t\n1,x\n", "run.csv:2:3: expected a number, got \"x\"");
}

TEST(CsvReaderBadInput, UnknownUnitInHeaderNamesIt) {
  ExpectBadInput("t [s],x [furlong]\n0,1\n",
                 "run.csv:1:10: unknown unit \"furlong\" (known: s, ms, m, mm, um, µm, in, Pa, kPa, "
                 "MPa, bar, psi, m^3/s, m3/s, L/min, l/min, lpm, gpm, V, mV, A, mA, degC, °C, C, K, "
                 "degF, °F, rad, deg, °, m/s, mm/s, rad/s, deg/s, m^2, cm^2, mm^2, in^2, 1, -)");
}

TEST(CsvReaderBadInput, UnitOfTheWrongQuantityForTheRole) {
  ExpectBadInput("t [s],x [psi]\n0,1\n",
                 "run.csv:1:10: column \"x [psi]\": unit \"psi\" is a pressure unit; role 'x' needs "
                 "a length unit");
}

TEST(CsvReaderBadInput, MissingRoleListsNeededRolesAndHeadersFound) {
  ReadOptions options;
  options.required_roles = {Role::kSpool, Role::kPressureDrop, Role::kFlow};
  ExpectBadInput("t [s],x [mm],dp [bar]\n0,1,2\n",
                 "run.csv: missing column for role 'q' (needed: x, dp, q; headers found: "
                 "\"t [s]\", \"x [mm]\", \"dp [bar]\")",
                 options);
  ExpectBadInput("t [s],p1 [bar]\n0,1\n",
                 "run.csv: missing columns for roles 'x', 'dp', 'q' (needed: x, dp, q; headers "
                 "found: \"t [s]\", \"p1 [bar]\")",
                 options);
}

TEST(CsvReaderBadInput, TimeNotStrictlyIncreasingNamesTheFirstOffendingLine) {
  ExpectBadInput("t [s],x [mm]\n0,1\n0.1,1\n0.1,2\n0.05,3\n",
                 "run.csv:4: time not strictly increasing (t = 0.1 s after 0.1 s)");
  ExpectBadInput("t [ms],x [mm]\n0,1\n20,1\n10,2\n",
                 "run.csv:4: time not strictly increasing (t = 0.01 s after 0.02 s)");
}

// Over 1 MiB of rows the reader parses two halves on two threads: an error in the second half
// carries the whole file's line number, and the first error in file order is the one reported.
TEST(CsvReaderBadInput, LargeFileErrorsCarryTheWholeFilesLineNumbers) {
  std::string text = testing::LargeRecording();
  testing::SetLargeRow(&text, 90000, "0090000,abcdefg");
  ExpectBadInput(text, "run.csv:90002:9: expected a number, got \"abcdefg\"");
  testing::SetLargeRow(&text, 70000, "0070000,01400,1");
  ExpectBadInput(text, "run.csv:70002: expected 2 cells as in the header, got 3");
  testing::SetLargeRow(&text, 10000, "0010000,1e5e5xx");
  ExpectBadInput(text, "run.csv:10002:9: expected a number, got \"1e5e5xx\"");
}

// The time check spans the halves: a repeated time at each row around the middle of the rows
// (where the halves meet) is reported at its line.
TEST(CsvReaderBadInput, LargeFileTimeCheckSpansTheHalves) {
  for (std::size_t k = testing::kLargeRows / 2 - 2; k <= testing::kLargeRows / 2 + 2; ++k) {
    std::string text = testing::LargeRecording();
    char row[32];
    std::snprintf(row, sizeof row, "%07zu,%07zu", k - 1, 2 * k);
    testing::SetLargeRow(&text, k, row);
    const std::string t = std::to_string(k - 1);
    ExpectBadInput(text, "run.csv:" + std::to_string(k + 2) + ": time not strictly increasing (t = " + t + " s after " +
                             t + " s)");
  }
}

TEST(CsvReaderBadInput, EmptyFile) {
  ExpectBadInput("", "run.csv: empty file (no header row)");
  ExpectBadInput("# supply pressure: 650 psi\n\n# only comments\n", "run.csv: empty file (no header row)");
  ExpectBadInput("t [s],x [mm]\n\n", "run.csv: no data rows after the header (line 1)");
}

TEST(CsvReaderBadInput, RaggedRows) {
  ExpectBadInput("t [s],x [mm],q [lpm]\n0,1,2\n1,2\n", "run.csv:3: expected 3 cells as in the header, got 2");
  ExpectBadInput("t [s],x [mm]\n0,1,2\n", "run.csv:2: expected 2 cells as in the header, got 3");
}

TEST(CsvReaderBadInput, AmbiguousColumnsListTheCandidates) {
  ExpectBadInput("t [s],x [mm],spool [mm]\n0,1,2\n",
                 "run.csv:1:14: ambiguous columns for role 'x': \"x [mm]\" (column 2), "
                 "\"spool [mm]\" (column 3); choose one with --column x=HEADER");
}

TEST(CsvReaderBadInput, TwoHeadersWhoseWordsNameOneRole) {
  ExpectBadInput("t [s],x [mm],LVDT spool [mm]\n0,1,2\n",
                 "run.csv:1:14: ambiguous columns for role 'x': \"x [mm]\" (column 2), "
                 "\"LVDT spool [mm]\" (column 3); choose one with --column x=HEADER");
  ExpectBadInput("Time [s],P_A [bar],Pressure A [bar]\n0,1,2\n",
                 "run.csv:1:20: ambiguous columns for role 'p1': \"P_A [bar]\" (column 2), "
                 "\"Pressure A [bar]\" (column 3); choose one with --column p1=HEADER");
}

TEST(CsvReaderBadInput, HeaderNamingTwoRolesListsThemAndTheFlags) {
  ExpectBadInput("t [s],Supply pressure A [bar]\n0,1\n",
                 "run.csv:1:7: header \"Supply pressure A [bar]\" names more than one role: 'p1' "
                 "(words \"pressure\", \"a\"), 'ps' (words \"supply\", \"pressure\"); choose one "
                 "with --column p1=\"Supply pressure A [bar]\" or --column ps=\"Supply pressure A [bar]\"");
  ExpectBadInput("t [s];x [mm];Spool cylinder position [mm]\n0;1;2\n",
                 "run.csv:1:14: header \"Spool cylinder position [mm]\" names more than one role: "
                 "'x' (word \"spool\"), 'cyl' (word \"cylinder\"); choose one with "
                 "--column x=\"Spool cylinder position [mm]\" or --column cyl=\"Spool cylinder position [mm]\"");
  ExpectBadInput("Tank temperature [degC]\n1\n",
                 "run.csv:1:1: header \"Tank temperature [degC]\" names more than one role: 'pt' "
                 "(word \"tank\"), 'temp' (word \"temperature\"); choose one with "
                 "--column pt=\"Tank temperature [degC]\" or --column temp=\"Tank temperature [degC]\"");
}

TEST(CsvReaderBadInput, StrictMakesEmptyAndNanCellsErrors) {
  ReadOptions strict;
  strict.strict = true;
  ExpectBadInput("t [s],x [mm]\n0,1\n1, \n", "run.csv:3:3: empty cell (--strict)", strict);
  ExpectBadInput("t [s],x [mm]\n0,NaN\n", "run.csv:2:3: NaN cell (--strict)", strict);
}

TEST(CsvReaderBadInput, ColumnOverrideNamingNoHeader) {
  ReadOptions options;
  options.column_overrides[Role::kSpool] = "lvdt9";
  ExpectUsage("t [s],lvdt2 [mm]\n0,1\n",
              "run.csv: --column x=\"lvdt9\" matches no header (headers found: \"t [s]\", "
              "\"lvdt2 [mm]\")",
              options);
}

TEST(CsvReaderBadInput, TwoColumnOverridesNamingOneHeader) {
  ReadOptions options;
  options.column_overrides = {{Role::kPressureA, "p"}, {Role::kPressureB, "p [bar]"}};
  ExpectUsage("t [s],p [bar]\n0,1\n", "run.csv: --column p2=\"p [bar]\" names the column already given to role 'p1'",
              options);
}

TEST(CsvReaderBadInput, UnitOverrideUnknownOrOfTheWrongQuantity) {
  ReadOptions unknown;
  unknown.unit_overrides[Role::kFlow] = "furlong";
  const Error error = ParseError("q\n1\n", unknown);
  EXPECT_EQ(error.kind, Error::Kind::kUsage);
  EXPECT_TRUE(error.message.starts_with("--unit q=furlong: unknown unit \"furlong\" (known: s,")) << error.message;

  ReadOptions wrong;
  wrong.unit_overrides[Role::kSpool] = "psi";
  ExpectUsage("x\n1\n", "--unit x=psi: \"psi\" is a pressure unit; role 'x' needs a length unit", wrong);
}

TEST(CsvReaderBadInput, UnreadableFile) {
  std::vector<std::string> warnings;
  const Expected<Recording> r = ReadRecording("/nonexistent/run.csv", {}, &warnings);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().kind, Error::Kind::kBadInput);
  EXPECT_EQ(r.error().message, "cannot open /nonexistent/run.csv: No such file or directory");
}

TEST(ParseRoleAssignmentsBadArg, MalformedUnknownOrRepeatedRole) {
  const auto expect_usage = [](const std::vector<std::string>& items, const std::string& message) {
    const auto parsed = ParseRoleAssignments(items);
    ASSERT_FALSE(parsed.has_value());
    EXPECT_EQ(parsed.error().kind, Error::Kind::kUsage);
    EXPECT_EQ(parsed.error().message, message);
  };
  expect_usage({"x"}, "expected ROLE=VALUE, got \"x\"");
  expect_usage({"=mm"}, "expected ROLE=VALUE, got \"=mm\"");
  expect_usage({"x="}, "expected ROLE=VALUE, got \"x=\"");
  expect_usage({"spool=mm"},
               "unknown role \"spool\" in \"spool=mm\" (roles: t, x, dp, p1, p2, ps, pt, q, v, temp, theta, cyl, "
               "theta_d, x_cmd)");
  expect_usage({"x=a", "x=b"}, "role 'x' given twice (\"x=a\", \"x=b\")");
}

}  // namespace
}  // namespace valvemap

// The sysid tool's Run... functions: the real-data benchmark, exit codes and pinned messages.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "stage/response_fit.h"
#include "stage/stage_documents.h"
#include "stage/thesis_parameters.h"
#include "stream_capture.h"
#include "sysid/fit_command.h"
#include "sysid/step_command.h"
#include "sysid/sysid_common.h"
#include "tolerance.h"

namespace valvemap {
namespace {

const std::string kActuator =
    std::string(VALVEMAP_SOURCE_DIR) + "/data/external/hydraulic-actuator-sjoberg/actuator.csv";

// The sysid acceptance: the linear-model level on the Linköping actuator, validation half.
constexpr double kMaxValidationRms = 1.0;
constexpr double kMinValidationFitPct = 35.0;

// The single-record protocol on the actuator: first half for fitting, second for validation.
FitCommandOptions ActuatorOptions(const std::string& model) {
  FitCommandOptions options;
  options.files = {kActuator};
  options.input = "u";
  options.output = "p";
  options.model = model;
  options.split = 0.5;
  return options;
}

nlohmann::json FitActuator(const std::string& model, int* code) {
  FitCommandOptions options = ActuatorOptions(model);
  options.output_options.json = true;
  std::ostringstream out;
  *code = RunFit(options, out);
  return *code == 0 ? nlohmann::json::parse(out.str()) : nlohmann::json();
}

TEST(SysidFitCommandTest, ActuatorBenchmarkReachesTheLinearModelLevel) {
  int code = 0;
  const nlohmann::json arx = FitActuator("arx:3,2,1", &code);
  ASSERT_EQ(code, 0);
  const nlohmann::json process = FitActuator("p2ud", &code);  // the underdamped pair the record needs
  ASSERT_EQ(code, 0);
  for (const nlohmann::json* doc : {&arx, &process}) {
    EXPECT_LE((*doc)["validation"]["rms"].get<double>(), kMaxValidationRms) << (*doc)["model"];
    EXPECT_GE((*doc)["validation"]["fit_pct"].get<double>(), kMinValidationFitPct) << (*doc)["model"];
    EXPECT_EQ((*doc)["validation"]["samples"], 512);
    EXPECT_TRUE((*doc).contains("delay_s"));
  }
  EXPECT_EQ(arx["schema"], "valvemap/process-model/1");
  // p2ud leaves the dead time on its lower bound, 0 s: no linear interval for it, the others have one.
  EXPECT_EQ(process["delay_s"].get<double>(), 0.0);
  EXPECT_TRUE(process["ci95"]["delay_s"].is_null());
  EXPECT_EQ(process["ci95"]["gain"].size(), 2u);
  // For context (SOURCE.md; the published figures are recalled, not verified against the papers):
  std::cout << "Linköping hydraulic actuator, validation simulation RMS (samples 513..1024):\n"
            << "  ours ARX [3 2 1] + constant  " << arx["validation"]["rms"] << " (fit " << arx["validation"]["fit_pct"]
            << " %)\n"
            << "  ours p2ud process model      " << process["validation"]["rms"] << " (fit "
            << process["validation"]["fit_pct"] << " %)\n"
            << "  recalled, NOT verified: Sjoberg et al. 1995 linear ARX 0.925, sigmoid network 0.328;\n"
            << "  Doerr et al. 2018: GP-NARX 0.627, NIGP 0.599, REVARB-1 0.438, REVARB-2 0.613, MSGP 0.771,\n"
            << "  SS-GP-SSM 0.696, PR-SSM 0.502\n";
}

// The residual analysis of the fit (signal/residual_analysis.h): 25 autocorrelation and 51
// cross-correlation lags of the 512 estimation samples against the 99 % band 2.5758 / sqrt(512),
// and the failing lags are exactly those outside it. The linear models leave the actuator's
// residuals correlated at lag 1 (its simulation fit is 53 %, far from the noise floor).
TEST(SysidFitCommandTest, ResidualsAreCheckedAgainstTheirWhiteNoiseBand) {
  int code = 0;
  const nlohmann::json doc = FitActuator("p2ud", &code);
  ASSERT_EQ(code, 0);
  const nlohmann::json& residuals = doc["residuals"];
  EXPECT_EQ(residuals["samples"].get<double>(), 512.0);
  for (const char* name : {"whiteness", "cross_correlation"}) {
    const nlohmann::json& c = residuals[name];
    const double bound = c["bound_99"].get<double>();
    EXPECT_NEAR(bound, 2.5758293035489004 / std::sqrt(512.0), 1e-15) << name;
    std::vector<int> outside;
    for (std::size_t i = 0; i < c["lags"].size(); ++i) {
      if (std::abs(c["values"][i].get<double>()) > bound) outside.push_back(c["lags"][i].get<int>());
    }
    EXPECT_EQ(c["failing_lags"].get<std::vector<int>>(), outside) << name;
  }
  EXPECT_EQ(residuals["whiteness"]["lags"].size(), 25u);
  EXPECT_EQ(residuals["cross_correlation"]["lags"].size(), 51u);
  EXPECT_EQ(residuals["whiteness"]["failing_lags"][0], 1);
  // --plot adds the figure of both correlograms beside the fit's.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("valvemap-resid-" + std::to_string(::getpid()));
  FitCommandOptions options = ActuatorOptions("p2ud");
  options.plot_dir = folder.string();
  std::ostringstream out;
  ASSERT_EQ(RunFit(options, out), 0);
  EXPECT_GT(std::filesystem::file_size(folder / "fit-residuals.png"), 1000u);
  std::filesystem::remove_all(folder);
}

TEST(SysidFitCommandTest, LowFitBelowTheThresholdIsAFailedCheck) {
  FitCommandOptions options;
  options.files = {kActuator};
  options.input = "u";
  options.output = "p";
  options.model = "arx:3,2,1";
  options.split = 0.5;
  options.min_fit_pct = 60.0;  // the linear models reach ~40 % here
  std::ostringstream out;
  EXPECT_EQ(RunFit(options, out), 1);
}

TEST(SysidFitCommandTest, MissingInputColumnIsBadInput) {
  FitCommandOptions options;
  options.files = {kActuator};
  options.input = "valve";
  options.output = "p";
  std::ostringstream out;
  EXPECT_EQ(RunFit(options, out), 3);
}

TEST(SysidFitCommandTest, BadModelIsAUsageError) {
  FitCommandOptions options;
  options.files = {kActuator};
  options.input = "u";
  options.output = "p";
  options.model = "p4";
  std::ostringstream out;
  EXPECT_EQ(RunFit(options, out), 2);
}

// A main-stage step record, first-order with time constant `tau_s` for the spool, 100 Hz.
std::string StepFile(const std::string& name, double duration_s, double tau_s, bool flat) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("valvemap_sysid_" + name + ".csv");
  std::ofstream file(path);
  file << "# supply pressure: 4.48 MPa\n# temperature: 30 degC\nt [s],v [V],dp_pilot [MPa],x [mm]\n";
  for (int k = 0; k <= static_cast<int>(duration_s * 100); ++k) {
    const double t = k * 0.01, on = t >= 1.0 ? 1.0 : 0.0;
    const double x = flat ? 0.5 : on * 1.0 * (1.0 - std::exp(-(t - 1.0) / tau_s));
    file << t << "," << 0.5 * on << "," << 0.03 * on << "," << x << "\n";
  }
  return path.string();
}

int RunMain(const std::string& file, std::ostream& err_sink) {
  StepCommandOptions options;
  options.stage = "main";
  options.files = {file};
  options.fix = {"m=" + std::to_string(thesis::kSpoolMass_kg)};
  std::ostringstream out;
  std::streambuf* saved = std::cerr.rdbuf(err_sink.rdbuf());
  const int code = RunStep(options, out);
  std::cerr.rdbuf(saved);
  return code;
}

TEST(SysidStepCommandTest, BadStepRecordsAreRefusedWithAClearMessage) {
  struct Case {
    std::string file;
    std::string message;
  } cases[] = {
      {StepFile("unsettled", 12.0, 8.0, false), "does not settle within the record"},
      {StepFile("short", 3.0, 5.0, false), "is shorter than the time constant"},
      {StepFile("flat", 20.0, 1.0, true), "no run moved the spool"},
  };
  for (const Case& c : cases) {
    std::ostringstream err;
    EXPECT_EQ(RunMain(c.file, err), 3) << c.file;
    EXPECT_NE(err.str().find(c.message), std::string::npos) << err.str();
  }
  std::ostringstream err;
  EXPECT_EQ(RunMain(StepFile("good", 20.0, 1.0, false), err), 0) << err.str();
}

TEST(SysidStepCommandTest, ValidationRunsAreReported) {
  StepCommandOptions options;
  options.stage = "main";
  options.files = {StepFile("estimate", 20.0, 1.0, false)};
  options.validate = {StepFile("check", 25.0, 1.0, false)};
  options.fix = {"m=" + std::to_string(thesis::kSpoolMass_kg)};
  options.output_options.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunStep(options, out), 0);
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  ASSERT_EQ(doc["validation"].size(), 1u);
  // The same first-order spool in a longer record: the model fitted on the first reproduces it.
  EXPECT_GT(doc["validation"][0]["fit_pct"].get<double>(), 99.0);
  EXPECT_EQ(doc["schema"], "valvemap/main-stage/1");
}

// The bundled primary-stage steps (data/sim-primary, the default rig) are all at the one
// supply setting 4.48 MPa (record means 4.4796, 4.4801, 4.4798 MPa). A law through them used to
// print a = 8.19 /V, b = -3.65e7 Pa/V; only K_p there is determined. The default rig's K_p(4.48
// MPa) = 1.58e-2 x 4.48e6 + 1.23e5 = 1.938e5 Pa/V (eq 2.17); its command play lowers the
// effective gain of small steps (sysid_sim_test.cc), 1.9 % on the mean of the three, so 3 %.
constexpr double kBundledGainTolerance = 0.03;

TEST(SysidStepCommandTest, OnePressureStepsReportTheNonSeparablePairAndTheDeterminedGain) {
  const std::string folder = std::string(VALVEMAP_SOURCE_DIR) + "/data/sim-primary/";
  StepCommandOptions options;
  options.stage = "primary";
  options.files = {folder + "primary-step_0.5V.csv", folder + "primary-step_1.5V.csv", folder + "primary-step_3V.csv"};
  options.free_gain = true;
  std::ostringstream table;
  ASSERT_EQ(RunStep(options, table), 0);
  EXPECT_NE(table.str().find("\n  a and b are not separable: every step is at Ps = 4.48 MPa; K_p(4.48 MPa) = 1.90e+05 "
                             "Pa/V is determined\n"),
            std::string::npos)
      << table.str();
  EXPECT_EQ(table.str().find("gain law: a ="), std::string::npos) << table.str();  // never a and b

  options.output_options.json = true;
  options.output_options.output_path =
      (std::filesystem::temp_directory_path() / "valvemap_sysid_one_setting.json").string();
  std::ostringstream json;
  ASSERT_EQ(RunStep(options, json), 0);
  const nlohmann::json law = nlohmann::json::parse(json.str())["gain_law"];
  // Read back (--gain-law, --primary): K_p valid at that pressure only.
  const Expected<PrimaryStageModel> model = ReadPrimaryStage(options.output_options.output_path, true);
  ASSERT_TRUE(model.has_value()) << model.error().message;
  EXPECT_EQ(model->slope_per_V, 0.0);
  EXPECT_EQ(model->offset_Pa_per_V, law["gain_Pa_per_V"].get<double>());
  EXPECT_EQ(model->supply_min_Pa, model->supply_max_Pa);
  EXPECT_EQ(law["separable"], false);
  EXPECT_TRUE(law["slope_per_V"].is_null());
  EXPECT_TRUE(law["offset_Pa_per_V"].is_null());
  const double truth = thesis::kPrimaryGainSlope_per_V * 4.48e6 + thesis::kPrimaryGainOffset_Pa_per_V;
  EXPECT_TRUE(testing::IsNearRelative(law["gain_Pa_per_V"].get<double>(), truth, kBundledGainTolerance, "K_p [Pa/V]"));
  EXPECT_TRUE(testing::IsNearRelative(law["supply_Pa"].get<double>(), 4.48e6, 1e-3, "Ps [Pa]"));
  // The interval is centred on K_p and wider than one standard error.
  const double low = law["gain_ci95_Pa_per_V"][0], high = law["gain_ci95_Pa_per_V"][1];
  EXPECT_TRUE(testing::IsNearRelative(0.5 * (low + high), law["gain_Pa_per_V"].get<double>(), 1e-12, "CI centre"));
  EXPECT_GT(0.5 * (high - low), law["gain_se_Pa_per_V"].get<double>());
}

// What `sysid step` reports (exit 1, no document) when the shared check finds a weak direction.
TEST(SysidStepCommandTest, UndeterminedParametersAreAFailedCheckNamingTheDirection) {
  ResponseFit fit;
  fit.identifiability.identifiable = false;
  fit.identifiability.reciprocal_condition = 0.0;
  fit.identifiability.unidentifiable = "+0.71 k1 -0.71 k2";
  const std::optional<Error> error = sysid::Undetermined(fit);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->kind, Error::Kind::kCheckFailed);
  EXPECT_EQ(error->message,
            "check failed: the data do not determine every parameter: singular value ratio 0 < 1e-07 along +0.71 k1 "
            "-0.71 k2");
  fit.identifiability.identifiable = true;
  EXPECT_FALSE(sysid::Undetermined(fit).has_value());
}

// A record whose output follows its input within one sample: a p1 model's time constant
// runs to its lower bound (Ts / 100, process_fit.h), where the response no longer depends on it.
TEST(SysidFitCommandTest, UndeterminedTimeConstantIsAFailedCheckWithNoDocument) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "valvemap-sysid-fit-undetermined";
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "static.csv").string(), document = (dir / "model.json").string();
  std::filesystem::remove(document);
  {
    std::ofstream out(csv);
    out << "t [s],u [V],y [V]\n";
    for (int k = 0; k < 200; ++k) {
      const double u = (k / 20) % 2 == 0 ? 0.0 : 1.0 + 0.5 * ((k / 40) % 3);  // steps of three heights
      out << 0.01 * k << "," << u << "," << 2.0 * u + 0.5 << "\n";
    }
  }
  FitCommandOptions options;
  options.files = {csv};
  options.input = "u";
  options.output = "y";
  options.model = "p1";
  options.output_options.output_path = document;
  std::ostringstream out;
  testing::CerrCapture errors;
  EXPECT_EQ(RunFit(options, out), 1);
  // The ratio is round-off (the response does not depend on tp1_s there: 0 or ~1e-9 by the
  // path the solve took); the message around it is exact.
  const std::string text = errors.text();
  const std::string head = "sysid fit: check failed: the data do not determine every parameter: singular value ratio ";
  const std::string tail = " < 1e-07 along +1.00 tp1_s\n";
  ASSERT_TRUE(text.starts_with(head) && text.ends_with(tail)) << text;
  EXPECT_LT(std::stod(text.substr(head.size(), text.size() - head.size() - tail.size())), 1e-7);
  EXPECT_EQ(out.str(), "");
  EXPECT_FALSE(std::filesystem::exists(document));
}

TEST(SysidFitCommandTest, ParameterOnItsBoundHasNoInterval) {
  ResponseFit fit;
  fit.parameters = {0.0, 2.0};
  fit.on_bound = {true, false};
  fit.uncertainty = ParameterCovariance{};
  fit.uncertainty->standard_errors = {3.0, 0.25};
  fit.uncertainty->half_width_95 = {6.0, 0.5};
  EXPECT_EQ(sysid::ParameterWithInterval(fit, 0, "s"), "0 s (on its bound: no linear interval)");
  EXPECT_EQ(sysid::ParameterWithInterval(fit, 1, "s"), "2 s +- 0.25 s (95 % CI 1.5 .. 2.5 s)");
}

// A CSV record (one header line) cut into four files of a quarter of its rows each.
std::vector<std::string> Quarters(const std::string& csv, const std::string& tag) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("valvemap-sysid-fit-quarters-" + tag);
  std::filesystem::create_directories(dir);
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  std::vector<std::string> files;
  for (std::size_t q = 0; q < 4; ++q) {
    files.push_back((dir / ("quarter" + std::to_string(q + 1) + ".csv")).string());
    std::ofstream out(files.back());
    out << header << "\n";
    for (std::size_t k = q * rows.size() / 4; k < (q + 1) * rows.size() / 4; ++k) out << rows[k] << "\n";
  }
  return files;
}

FitCommandOptions QuartersProtocol(const std::vector<std::string>& quarters, const std::string& output,
                                   const std::string& model) {
  FitCommandOptions options;
  options.files = {quarters[0], quarters[2]};
  options.validate = {quarters[1], quarters[3]};
  options.input = "u";
  options.output = output;
  options.model = model;
  options.output_options.json = true;
  return options;
}

// The Linköping actuator record (1024 samples, no time column) in quarters: fitted on quarters
// 1 and 3 (shared dynamics; an offset and an initial state each), validated on 2 and 4 (each from
// its own estimated initial state and offset). The four records are kept apart throughout; the
// figures beside the half/half protocol are printed (docs/sysid.md).
TEST(SysidFitCommandTest, ActuatorQuartersAreFourRecords) {
  int code = 0;
  const nlohmann::json halves = FitActuator("p2ud", &code);
  ASSERT_EQ(code, 0);
  const std::vector<std::string> quarters = Quarters(kActuator, "actuator");
  std::ostringstream out;
  testing::CerrCapture warnings;  // no time column: --ts default, one warning per file
  ASSERT_EQ(RunFit(QuartersProtocol(quarters, "p", "p2ud"), out), 0) << warnings.text();
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  std::cout << "Linköping actuator p2ud validation fit: halves " << halves["validation"]["fit_pct"]
            << " %, quarters 1+3 -> 2+4 " << doc["validation"]["fit_pct"] << " %\n";
  ASSERT_EQ(doc["estimation"]["records"].size(), 2u);
  ASSERT_EQ(doc["validation"]["records"].size(), 2u);
  EXPECT_EQ(doc["estimation"]["samples"], 512);
  EXPECT_EQ(doc["validation"]["samples"], 512);
  EXPECT_EQ(doc["estimation"]["records"][1]["file"], quarters[2]);
  EXPECT_EQ(doc["validation"]["records"][1]["file"], quarters[3]);
  for (const nlohmann::json& record : doc["validation"]["records"]) {
    EXPECT_EQ(record["samples"], 256);
    EXPECT_TRUE(record["offset"].is_number());
  }
}

// The four ways to fit two quarters of the Linköping record and validate on the other two, p2u,
// against an independent oracle (tests/oracles/actuator_quarters.py: scipy's zero-order-hold
// discretisation, the gain, offsets and initial states by least squares, a dense (Tw, zeta) grid
// for the global basin, then Nelder-Mead). Printed by the oracle: Tw [samples], zeta, K, fit % of
// the estimation and of the validation records. The fit must find the oracle's global minimum
// (a lightly damped resonance, zeta 0.02..0.06); the validation figures spread over 14 points
// between the splits of this one record (docs/sysid.md, several records in one sysid fit).
struct QuarterSplit {
  std::size_t fit[2];
  std::size_t validate[2];
  double tw, zeta, gain, estimation_pct, validation_pct;
};
constexpr QuarterSplit kOracleSplits[] = {
    {{0, 2}, {1, 3}, 3.8796, 0.0387, -2.0222, 56.589, 34.746},
    {{0, 1}, {2, 3}, 3.5592, 0.0613, -1.8401, 55.393, 43.501},
    {{1, 3}, {0, 2}, 3.5775, 0.0488, -1.5722, 46.524, 48.992},
    {{2, 3}, {0, 1}, 3.7300, 0.0224, -1.6616, 45.559, 48.370},
};
constexpr double kOracleRelative = 5e-4;  // the oracle prints 4-5 significant digits
constexpr double kOracleZeta = 1e-4;      // printed to 4 decimals
constexpr double kOracleFitPct = 0.01;    // [percentage points]

TEST(SysidFitCommandTest, ActuatorQuarterSplitsMatchTheOracle) {
  const std::vector<std::string> quarters = Quarters(kActuator, "oracle");
  for (const QuarterSplit& split : kOracleSplits) {
    FitCommandOptions options = QuartersProtocol(quarters, "p", "p2u");
    options.files = {quarters[split.fit[0]], quarters[split.fit[1]]};
    options.validate = {quarters[split.validate[0]], quarters[split.validate[1]]};
    std::ostringstream out;
    testing::CerrCapture warnings;  // no time column: --ts default, one warning per file
    ASSERT_EQ(RunFit(options, out), 0) << warnings.text();
    const nlohmann::json doc = nlohmann::json::parse(out.str());
    const nlohmann::json& p = doc["parameters"];
    const std::string name = "quarters " + std::to_string(split.fit[0] + 1) + "+" + std::to_string(split.fit[1] + 1);
    EXPECT_TRUE(testing::IsNearRelative(p["tw_s"].get<double>(), split.tw, kOracleRelative, name + " Tw"));
    EXPECT_NEAR(p["zeta"].get<double>(), split.zeta, kOracleZeta) << name;
    EXPECT_TRUE(testing::IsNearRelative(p["gain"].get<double>(), split.gain, kOracleRelative, name + " K"));
    EXPECT_NEAR(doc["estimation"]["fit_pct"].get<double>(), split.estimation_pct, kOracleFitPct) << name;
    EXPECT_NEAR(doc["validation"]["fit_pct"].get<double>(), split.validation_pct, kOracleFitPct) << name;
  }
}

// Two simulated records of one first-order-plus-dead-time system, y = K e^{-Td s}/(tau s + 1) u
// + y0, with different offsets, lengths and sample rates, and a little noise (fixed seed).
constexpr double kGain = 2.0, kTau_s = 0.5, kDelay_s = 0.1;
constexpr double kSharedDynamicsTolerance = 0.02;

std::string SimulatedRecord(const std::string& name, double ts_s, int samples, double offset, unsigned seed) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("valvemap-sysid-fit-" + name + ".csv");
  std::vector<double> u(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const int block = static_cast<int>(k * ts_s / 0.8);  // a new level every 0.8 s
    u[static_cast<std::size_t>(k)] = std::sin(1.7 * block + seed) + 0.5 * std::cos(0.9 * block * block);
  }
  const std::vector<double> y =
      SimulateRecord({name, u, u, ts_s, std::nullopt}, {TransferFunction{{kGain}, {kTau_s, 1.0}}, kDelay_s, offset});
  std::mt19937 noise(seed);
  std::ofstream file(path);
  file << "t [s],u [V],y [V]\n";
  for (int k = 0; k < samples; ++k) {
    const double e = 0.01 * (static_cast<double>(noise()) / 4294967296.0 - 0.5);
    file << k * ts_s << "," << u[static_cast<std::size_t>(k)] << "," << y[static_cast<std::size_t>(k)] + e << "\n";
  }
  return path.string();
}

TEST(SysidFitCommandTest, TwoRecordsShareTheDynamicsAndKeepTheirOffsets) {
  FitCommandOptions options;
  options.files = {SimulatedRecord("fast", 0.01, 900, 1.5, 1), SimulatedRecord("slow", 0.025, 400, -0.8, 2)};
  options.input = "u";
  options.output = "y";
  options.model = "p1d";
  options.output_options.json = true;
  std::ostringstream out;
  ASSERT_EQ(RunFit(options, out), 0);
  const nlohmann::json doc = nlohmann::json::parse(out.str());
  const nlohmann::json& p = doc["parameters"];
  EXPECT_TRUE(testing::IsNearRelative(p["gain"].get<double>(), kGain, kSharedDynamicsTolerance, "gain"));
  EXPECT_TRUE(testing::IsNearRelative(p["tp1_s"].get<double>(), kTau_s, kSharedDynamicsTolerance, "tau [s]"));
  EXPECT_TRUE(testing::IsNearRelative(p["delay_s"].get<double>(), kDelay_s, kSharedDynamicsTolerance, "delay [s]"));
  const nlohmann::json& records = doc["estimation"]["records"];
  ASSERT_EQ(records.size(), 2u);
  EXPECT_TRUE(
      testing::IsNearRelative(records[0]["offset"].get<double>(), 1.5, kSharedDynamicsTolerance, "offset 1 [V]"));
  EXPECT_TRUE(
      testing::IsNearRelative(records[1]["offset"].get<double>(), -0.8, kSharedDynamicsTolerance, "offset 2 [V]"));
  EXPECT_EQ(records[0]["samples"], 900);
  EXPECT_EQ(records[1]["samples"], 400);
  EXPECT_NEAR(records[1]["ts_s"].get<double>(), 0.025, 1e-12);
  EXPECT_EQ(p["offset"], records[0]["offset"]);
  EXPECT_TRUE(records[1]["offset_se"].is_number());
}

// The quarters protocol on a simulated record (the first-order-plus-dead-time system above,
// 1024 samples at 10 ms, offset 0.3) judges the model as the half/half protocol does: validation
// fit within 1 percentage point.
constexpr double kQuarterProtocolTolerancePct = 1.0;

TEST(SysidFitCommandTest, QuartersProtocolValidatesAsTheHalves) {
  const std::string whole = SimulatedRecord("whole", 0.01, 1024, 0.3, 4);
  FitCommandOptions halves;
  halves.files = {whole};
  halves.input = "u";
  halves.output = "y";
  halves.split = 0.5;
  halves.output_options.json = true;
  std::ostringstream half_out, quarter_out;
  ASSERT_EQ(RunFit(halves, half_out), 0);
  ASSERT_EQ(RunFit(QuartersProtocol(Quarters(whole, "simulated"), "y", "p1d"), quarter_out), 0);
  const double half_fit = nlohmann::json::parse(half_out.str())["validation"]["fit_pct"];
  const double quarter_fit = nlohmann::json::parse(quarter_out.str())["validation"]["fit_pct"];
  std::cout << "simulated p1d record, validation fit: halves " << half_fit << " %, quarters 1+3 -> 2+4 " << quarter_fit
            << " %\n";
  EXPECT_NEAR(quarter_fit, half_fit, kQuarterProtocolTolerancePct);
}

TEST(SysidFitCommandTest, RecordsWithDifferentQuantitiesAreRefused) {
  const std::string first = SimulatedRecord("volts", 0.01, 300, 0.0, 3);
  const std::filesystem::path other = std::filesystem::temp_directory_path() / "valvemap-sysid-fit-millimetres.csv";
  {
    std::ofstream file(other);
    file << "t [s],u [V],y [mm]\n";
    for (int k = 0; k < 300; ++k) file << 0.01 * k << "," << (k / 50) % 2 << "," << 0.1 * k << "\n";
  }
  FitCommandOptions options;
  options.files = {first};
  options.validate = {other.string()};
  options.input = "u";
  options.output = "y";
  std::ostringstream out;
  testing::CerrCapture errors;
  EXPECT_EQ(RunFit(options, out), 3);
  EXPECT_EQ(errors.text(), "sysid fit: " + other.string() + ": input in V and output in m, but " + first +
                               " has input in V and output in V: every record must carry the same quantities\n");

  // A second fitting record without the output column.
  const std::filesystem::path missing = std::filesystem::temp_directory_path() / "valvemap-sysid-fit-no-output.csv";
  {
    std::ofstream file(missing);
    file << "t [s],u [V],z [V]\n";
    for (int k = 0; k < 300; ++k) file << 0.01 * k << "," << (k / 50) % 2 << "," << 0.0 << "\n";
  }
  options.files = {first, missing.string()};
  options.validate.clear();
  testing::CerrCapture missing_errors;
  EXPECT_EQ(RunFit(options, out), 3);
  EXPECT_EQ(missing_errors.text(),
            "sysid fit: " + missing.string() + ": missing output column \"y\" (columns: t, u, z)\n");

  // ARX and --split take one fitting record.
  options.files = {first, first};
  options.model = "arx:2,2,1";
  testing::CerrCapture arx_errors;
  EXPECT_EQ(RunFit(options, out), 2);
  EXPECT_EQ(arx_errors.text(), "sysid fit: an ARX model fits one record: give one, or a process model (p1d, ...)\n");
}

TEST(SysidStepCommandTest, UnknownStageIsAUsageError) {
  StepCommandOptions options;
  options.stage = "pilot";
  options.files = {kActuator};
  std::ostringstream out;
  EXPECT_EQ(RunStep(options, out), 2);
}

}  // namespace
}  // namespace valvemap

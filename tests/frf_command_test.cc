// sysid frf on the simulated valve's spool loop (valvesim freq-response) against the exact
// frequency response of lib/sim's linearised stages, the large-signal drop, and the real
// Linköping actuator record; the command's exit codes and messages.
#include "sysid/frf_command.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "frf/frf_analysis.h"
#include "sim/procedures.h"
#include "sim/spool_controller.h"
#include "sim/valve_stages.h"
#include "stream_capture.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

// The acceptance: the small-amplitude -3 dB and -90 degree frequencies within 3 % of the exact
// response of the linearised stages.
constexpr double kExactTolerance = 0.03;
// The large-signal drop: at 90 % of the rated command the -3 dB frequency is well below the
// small-signal one (rate saturation; the chirp at 90 % needs up to 4x the 9.7 mm/s the 3 V drive
// gives the spool).
constexpr double kLargeSignalRatio = 0.6;

const std::string kActuator =
    std::string(VALVEMAP_SOURCE_DIR) + "/data/external/hydraulic-actuator-sjoberg/actuator.csv";

// The exact closed-loop response x / x_cmd of the spool loop as the rig runs it, at z = e^{jwT}:
// the stages' linear part (valve_stages.h: tau_p dP' + dP = K_p K_T V, m x'' + beta x' + k x =
// A_p dP, eq 2.34) held over each control period T (zero-order hold, exact by the matrix
// exponential), the sensor read at the start of the period, and the PI of spool_controller.h,
// V_k = P e_k + I T sum_{i <= k} e_i, i.e. C(z) = P + I T z / (z - 1). T(z) = C G / (1 + C G).
class ExactSpoolLoop {
 public:
  ExactSpoolLoop(const sim::Rig& rig, double supply_Pa, double temperature_degC)
      : period_s_(rig.integration.control_period_s) {
    const sim::PrimaryStageParameters& p = rig.primary_stage;
    const sim::MainStageParameters& m = rig.main_stage;
    Eigen::Matrix4d augmented = Eigen::Matrix4d::Zero();
    augmented(0, 0) = -1.0 / p.time_constant_s;
    augmented(0, 3) =
        sim::PrimaryGain(p, supply_Pa) * sim::TemperatureGainFactor(p, temperature_degC) / p.time_constant_s;
    augmented(1, 2) = 1.0;
    augmented(2, 0) = m.pilot_area_m2 / m.mass_kg;
    augmented(2, 1) = -m.spring_N_per_m / m.mass_kg;
    augmented(2, 2) = -m.damping_Ns_per_m / m.mass_kg;
    const Eigen::Matrix4d exact = (augmented * period_s_).exp();
    phi_ = exact.topLeftCorner<3, 3>();
    gamma_ = exact.topRightCorner<3, 1>();
  }
  std::complex<double> Response(double f_hz) const {
    const std::complex<double> z = std::exp(std::complex<double>(0.0, 2.0 * std::numbers::pi * f_hz * period_s_));
    const Eigen::Matrix3cd resolvent = (z * Eigen::Matrix3cd::Identity() - phi_.cast<std::complex<double>>()).inverse();
    const std::complex<double> plant = (resolvent * gamma_.cast<std::complex<double>>())(1);
    const sim::SpoolLoopGains gains;
    const std::complex<double> controller =
        gains.proportional_V_per_m + gains.integral_V_per_m_s * period_s_ * z / (z - 1.0);
    return controller * plant / (1.0 + controller * plant);
  }
  // First frequency above f_lo where `level(f)` changes sign, by a scan and bisection.
  template <typename Level>
  double Crossing(Level level, double f_lo, double f_hi) const {
    for (double f = f_lo; f < f_hi; f *= 1.01) {
      if (level(f) * level(f * 1.01) > 0.0) continue;
      double a = f, b = f * 1.01;
      for (int i = 0; i < 60; ++i) (level(a) * level(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
      return 0.5 * (a + b);
    }
    return 0.0;
  }
  double Bandwidth_hz(double reference_hz) const {
    const double target = std::abs(Response(reference_hz)) * std::pow(10.0, -kBandwidthDrop_dB / 20.0);
    return Crossing([&](double f) { return std::abs(Response(f)) - target; }, reference_hz, 100.0);
  }
  double Phase90_hz() const {
    // The phase lag stays below 180 degrees up to the crossing: arg is continuous there.
    return Crossing([&](double f) { return std::arg(Response(f)) + std::numbers::pi / 2.0; }, 0.01, 100.0);
  }

 private:
  double period_s_;
  Eigen::Matrix3d phi_;
  Eigen::Matrix<double, 3, 1> gamma_;
};

FrfAnalysis Analyse(const sim::SimulatedRun& run) {
  const std::vector<double>& u = run.Values("x_cmd");
  const std::vector<double>& y = run.Values("x");
  FrfOptions options;
  options.model = "p3uz";
  Expected<FrfAnalysis> analysis = AnalyseFrequencyResponse({{run.name, u, y}}, 1e-3, options);
  VALVEMAP_CHECK(analysis.has_value());
  return std::move(*analysis);
}

class SpoolLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim::FreqResponseOptions options;
    options.signals = {"chirp"};
    options.circuits = {"blocked"};
    Expected<std::vector<sim::SimulatedRun>> runs = sim::SimulateFreqResponse({}, options);
    ASSERT_TRUE(runs.has_value());
    ASSERT_EQ(runs->size(), 2u);
    small_ = new FrfAnalysis(Analyse(runs->at(0)));
    large_ = new FrfAnalysis(Analyse(runs->at(1)));
    options_ = new sim::FreqResponseOptions(options);
  }
  static void TearDownTestSuite() {
    delete small_;
    delete large_;
    delete options_;
  }
  static FrfAnalysis* small_;
  static FrfAnalysis* large_;
  static sim::FreqResponseOptions* options_;
};
FrfAnalysis* SpoolLoop::small_ = nullptr;
FrfAnalysis* SpoolLoop::large_ = nullptr;
sim::FreqResponseOptions* SpoolLoop::options_ = nullptr;

TEST_F(SpoolLoop, SmallAmplitudeMatchesTheExactLinearisedResponse) {
  const ExactSpoolLoop exact(sim::DefaultRig(), options_->supply_Pa, options_->temperature_degC);
  const FrequencyPoint& reference = *std::find_if(small_->estimate.points.begin(), small_->estimate.points.end(),
                                                  [](const FrequencyPoint& p) { return p.reliable; });
  ASSERT_TRUE(small_->crossings.bandwidth_3db.found && small_->crossings.phase_90.found);
  EXPECT_TRUE(IsNearRelative(small_->crossings.bandwidth_3db.f_hz, exact.Bandwidth_hz(reference.f_hz), kExactTolerance,
                             "-3 dB [Hz]"));
  EXPECT_TRUE(IsNearRelative(small_->crossings.phase_90.f_hz, exact.Phase90_hz(), kExactTolerance, "-90 deg [Hz]"));
  EXPECT_FALSE(small_->rate_limit.rate_limited) << small_->rate_limit.fraction_at_peak;
}

TEST_F(SpoolLoop, LargeAmplitudeShowsAndReportsTheRateSaturation) {
  ASSERT_TRUE(large_->crossings.bandwidth_3db.found);
  EXPECT_LT(large_->crossings.bandwidth_3db.f_hz, kLargeSignalRatio * small_->crossings.bandwidth_3db.f_hz);
  EXPECT_TRUE(large_->rate_limit.rate_limited) << large_->rate_limit.fraction_at_peak;
  // The cap it found is the spool speed the 3 V drive gives: A_p K_p(Ps) 3 V / beta* (eq 2.34),
  // within the slope window's smoothing and the noise.
  const sim::Rig rig = sim::DefaultRig();
  const double cap = rig.main_stage.pilot_area_m2 * sim::PrimaryGain(rig.primary_stage, options_->supply_Pa) *
                     rig.primary_stage.saturation_V / rig.main_stage.damping_Ns_per_m;
  EXPECT_TRUE(IsNearRelative(large_->rate_limit.peak_rate, cap, 0.1, "peak spool rate [m/s]"));
}

FrfCommandOptions ActuatorOptions() {
  FrfCommandOptions options;
  options.files = {kActuator};
  options.input = "u";
  options.output = "p";
  options.ts_s = 1.0;
  options.output_options.json = true;
  return options;
}

TEST(FrfCommand, RealActuatorRecordReportsItsCoherenceHonestly) {
  std::ostringstream out;
  int code = 0;
  {
    testing::CerrCapture quiet;
    code = RunFrf(ActuatorOptions(), out);
  }
  ASSERT_EQ(code, 0);
  const nlohmann::json document = nlohmann::json::parse(out.str());
  EXPECT_EQ(document["schema"], "valvemap/frf/1");
  // Reliable exactly where the coherence reaches the threshold inside the excitation band.
  std::size_t reliable = 0;
  const double low = document["welch"]["band_hz"][0], high = document["welch"]["band_hz"][1];
  for (const auto& p : document["points"]) {
    const double c = p["coherence"], f = p["f_hz"];
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
    const bool expected = c >= 0.8 && f >= low * (1 - 1e-9) && f <= high * (1 + 1e-9);
    EXPECT_EQ(p["reliable"].get<bool>(), expected) << f << " Hz, coherence " << c;
    reliable += expected ? 1 : 0;
  }
  EXPECT_EQ(document["reliable_points"].get<std::size_t>(), reliable);
  EXPECT_LT(reliable, document["points"].size());  // the record's coherence is poor above ~0.02 cycles/sample
}

// The bundled 90 % chirp (data/sim-frf): the rate saturation is a warning and a field.
TEST(FrfCommand, RateLimitedRecordIsReportedAsSuch) {
  FrfCommandOptions options;
  options.files = {std::string(VALVEMAP_SOURCE_DIR) + "/data/sim-frf/freq-response_chirp_90pct_blocked.csv"};
  options.input = "x_cmd";
  options.output = "x";
  options.analysis.model = "p3uz";
  options.output_options.json = true;
  std::ostringstream out;
  testing::CerrCapture warnings;
  ASSERT_EQ(RunFrf(options, out), 0) << warnings.text();
  EXPECT_NE(warnings.text().find("sysid frf: warning: the output is rate-limited ("), std::string::npos)
      << warnings.text();
  const nlohmann::json document = nlohmann::json::parse(out.str());
  EXPECT_TRUE(document["rate_limit"]["rate_limited"].get<bool>());
  EXPECT_GE(document["rate_limit"]["fraction_at_peak"].get<double>(), kRateLimitedFraction);
}

TEST(FrfCommand, MissingColumnIsBadInput) {
  FrfCommandOptions options = ActuatorOptions();
  options.output = "q";
  std::ostringstream out;
  testing::CerrCapture error;
  EXPECT_EQ(RunFrf(options, out), 3);
  EXPECT_NE(error.text().find("missing output column \"q\""), std::string::npos) << error.text();
}

TEST(FrfCommand, BandNeedsTwoValues) {
  FrfCommandOptions options = ActuatorOptions();
  options.band_hz = {0.1};
  std::ostringstream out;
  testing::CerrCapture error;
  EXPECT_EQ(RunFrf(options, out), 2);
  EXPECT_EQ(error.text(), "sysid frf: --band-hz takes LOW,HIGH\n");
}

}  // namespace
}  // namespace valvemap

// sysid frf's acceptance on a known system: a second-order-plus-dead-time plant
//   G(s) = e^{-Td s} / (Tw^2 s^2 + 2 zeta Tw s + 1),  f_n = 5 Hz, zeta = 0.5, Td = 10 ms
// driven by a 0.1 -> 100 Hz log chirp sampled at 1 kHz for 30 s with 1 % output noise (seed 1).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "chirp_record.h"
#include "frf/frf_analysis.h"
#include "stage/process_fit.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearRelative;

constexpr double kNatural_hz = 5.0;
constexpr double kZeta = 0.5;
constexpr double kDelay_s = 0.01;
constexpr double kTs_s = 1e-3;
// The acceptance: the -3 dB and -90 degree frequencies within 3 % of the analytic values.
constexpr double kCrossingTolerance = 0.03;
// The acceptance: the frequency-domain and the time-domain fit agree on the dominant pole.
constexpr double kPoleTolerance = 0.05;

TransferFunction Plant() {
  const double tw = 1.0 / (2.0 * std::numbers::pi * kNatural_hz);
  return {{1.0}, {tw * tw, 2.0 * kZeta * tw, 1.0}};
}

// |G| = 1 / sqrt((1 - x^2)^2 + (2 zeta x)^2), x = f / f_n; with zeta = 1/2 the -3 dB condition
// (1 - x^2)^2 + x^2 = 2 is x^4 - x^2 - 1 = 0: x^2 = (1 + sqrt 5) / 2.
double AnalyticBandwidth_hz() { return kNatural_hz * std::sqrt((1.0 + std::sqrt(5.0)) / 2.0); }

// The phase -atan2(2 zeta x, 1 - x^2) - 2 pi f Td = -pi/2, solved by bisection (decreasing in f).
double AnalyticPhase90_hz() {
  const auto lag = [](double f) {
    const double x = f / kNatural_hz;
    return std::atan2(2.0 * kZeta * x, 1.0 - x * x) + 2.0 * std::numbers::pi * f * kDelay_s - std::numbers::pi / 2.0;
  };
  double lo = 0.1, hi = kNatural_hz;
  for (int i = 0; i < 100; ++i) (lag(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

class SopdtRecovery : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    record_ = new testing::ChirpRecord(testing::SimulateChirp(Plant(), kDelay_s, kTs_s, 30.0, 0.1, 100.0, 0.01, 1));
    FrfOptions options;
    options.model = "p2ud";
    Expected<FrfAnalysis> analysis = AnalyseFrequencyResponse({{"chirp", record_->u, record_->y}}, kTs_s, options);
    ASSERT_TRUE(analysis.has_value()) << analysis.error().message;
    analysis_ = new FrfAnalysis(std::move(*analysis));
  }
  static void TearDownTestSuite() {
    delete analysis_;
    delete record_;
  }
  static testing::ChirpRecord* record_;
  static FrfAnalysis* analysis_;
};
testing::ChirpRecord* SopdtRecovery::record_ = nullptr;
FrfAnalysis* SopdtRecovery::analysis_ = nullptr;

TEST_F(SopdtRecovery, BandwidthAndPhaseCrossingWithinThreePercent) {
  ASSERT_TRUE(analysis_->crossings.bandwidth_3db.found);
  ASSERT_TRUE(analysis_->crossings.phase_90.found);
  EXPECT_TRUE(IsNearRelative(analysis_->crossings.bandwidth_3db.f_hz, AnalyticBandwidth_hz(), kCrossingTolerance,
                             "-3 dB [Hz]"));
  EXPECT_TRUE(
      IsNearRelative(analysis_->crossings.phase_90.f_hz, AnalyticPhase90_hz(), kCrossingTolerance, "-90 deg [Hz]"));
  // The 1-sigma uncertainties are small against the 3 % but not zero (the coherence is < 1).
  EXPECT_GT(analysis_->crossings.bandwidth_3db.se_hz, 0.0);
  EXPECT_LT(analysis_->crossings.bandwidth_3db.se_hz, kCrossingTolerance * AnalyticBandwidth_hz());
  EXPECT_GT(analysis_->crossings.phase_90.se_hz, 0.0);
  EXPECT_LT(analysis_->crossings.phase_90.se_hz, kCrossingTolerance * AnalyticPhase90_hz());
}

TEST_F(SopdtRecovery, FittedModelGivesTheAnalyticCrossings) {
  ASSERT_TRUE(analysis_->fit.has_value()) << analysis_->fit_note;
  EXPECT_GT(analysis_->fit->fit_pct, 95.0);  // 1 % noise: the model explains nearly all of H
  ASSERT_TRUE(analysis_->fit_crossings.bandwidth_3db.found && analysis_->fit_crossings.phase_90.found);
  EXPECT_TRUE(IsNearRelative(analysis_->fit_crossings.bandwidth_3db.f_hz, AnalyticBandwidth_hz(), kCrossingTolerance,
                             "fit -3 dB [Hz]"));
  EXPECT_TRUE(IsNearRelative(analysis_->fit_crossings.phase_90.f_hz, AnalyticPhase90_hz(), kCrossingTolerance,
                             "fit -90 deg [Hz]"));
  EXPECT_TRUE(IsNearRelative(analysis_->fit->model.delay_s(), kDelay_s, 0.1, "fit delay [s]"));
}

TEST_F(SopdtRecovery, PointsOutsideTheChirpBandAreUnreliable) {
  for (const FrequencyPoint& p : analysis_->estimate.points) {
    if (p.f_hz > 200.0) {
      EXPECT_FALSE(p.reliable) << p.f_hz << " Hz";
    }
    // Inside the chirp where the response stands above the noise: |G(20 Hz)| = 1/15, and by
    // 50 Hz the response is down to the 1 % noise (coherence 0.7 there).
    if (p.f_hz >= 1.0 && p.f_hz <= 20.0) {
      EXPECT_TRUE(p.reliable) << p.f_hz << " Hz, coherence " << p.coherence;
    }
  }
  EXPECT_EQ(analysis_->estimate.overlap, 0.5);
  EXPECT_FALSE(analysis_->rate_limit.rate_limited);  // linear plant
}

// The fit's outcome as the shared summary (base/summary.h): Ceres' own words and counts, the
// costs half the weighted sum of squares of the winning start.
TEST_F(SopdtRecovery, SummaryOfTheConvergedAndOfAnIterationLimitedFit) {
  Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p2ud");
  ASSERT_TRUE(spec.has_value());
  const Expected<FrequencyFit> converged = FitFrequencyResponse(analysis_->estimate, *spec);
  ASSERT_TRUE(converged.has_value()) << converged.error().message;
  EXPECT_TRUE(converged->summary.IsSolutionUsable());
  EXPECT_EQ(converged->summary.final_cost, converged->cost);
  // Pinned as Ceres 2.1 words it; the costs to two digits (the start's and the solution's).
  EXPECT_EQ(converged->summary.BriefReport(),
            "converged after 9 iterations, cost 5.3e+06 -> 7.2e+01: Function tolerance reached. "
            "|cost_change|/cost: 7.860564e-16 <= 1.000000e-12");
  FrequencyFitOptions one_iteration;
  one_iteration.max_iterations = 1;
  const Expected<FrequencyFit> limited = FitFrequencyResponse(analysis_->estimate, *spec, one_iteration);
  ASSERT_TRUE(limited.has_value()) << limited.error().message;
  EXPECT_EQ(limited->summary.termination, Termination::kNoConvergence);
  EXPECT_FALSE(limited->summary.IsSolutionUsable());
  EXPECT_GT(limited->cost, converged->cost);
  EXPECT_EQ(limited->summary.BriefReport(),
            "not converged after 1 iteration, cost 1.9e+04 -> 3.3e+03: Maximum number of iterations reached. "
            "Number of iterations: 1.");
  one_iteration.max_iterations = 0;
  const Expected<FrequencyFit> refused = FitFrequencyResponse(analysis_->estimate, *spec, one_iteration);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().kind, Error::Kind::kUsage);
  EXPECT_EQ(refused.error().message, "max_iterations: expected at least 1 iteration");
}

TEST_F(SopdtRecovery, FrequencyAndTimeDomainFitsAgreeOnTheDominantPole) {
  ResponseRecord record{"chirp", record_->u, record_->y, kTs_s, 0.0};
  Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p2ud");
  ASSERT_TRUE(spec.has_value());
  Expected<ProcessFit> time_domain = FitProcessModel({record}, *spec);
  ASSERT_TRUE(time_domain.has_value()) << time_domain.error().message;
  const std::complex<double> td = DominantPole(time_domain->model.ToTransferFunction());
  ASSERT_TRUE(analysis_->fit.has_value()) << analysis_->fit_note;
  const std::complex<double> fd = DominantPole(analysis_->fit->model.ToTransferFunction());
  EXPECT_LE(std::abs(fd - td), kPoleTolerance * std::abs(td))
      << "frequency domain " << fd << ", time domain " << td << " rad/s";
}

}  // namespace
}  // namespace valvemap

namespace valvemap {
namespace {

// `--model DOC`: a process-model document's dynamics give the analytic figures exactly.
TEST(TimeDomainModel, ProcessModelDocumentGivesTheAnalyticCrossings) {
  const std::string path = (std::filesystem::temp_directory_path() / "frf_test_process_model.json").string();
  const TransferFunction g = Plant();
  nlohmann::ordered_json document{{"schema", "valvemap/process-model/1"},
                                  {"model", "p2ud"},
                                  {"numerator", g.numerator},
                                  {"denominator", g.denominator},
                                  {"delay_s", kDelay_s}};
  std::ofstream(path) << document.dump();
  Expected<TimeDomainModel> model = ReadTimeDomainModel(path);
  ASSERT_TRUE(model.has_value()) << model.error().message;
  const CrossingFigures figures = ModelCrossings(model->g, model->delay_s, 0.01, 100.0);
  constexpr double kSolved = 1e-6;  // bisection to double precision
  EXPECT_TRUE(IsNearRelative(figures.bandwidth_3db.f_hz, AnalyticBandwidth_hz(), kSolved, "-3 dB [Hz]"));
  EXPECT_TRUE(IsNearRelative(figures.phase_90.f_hz, AnalyticPhase90_hz(), kSolved, "-90 deg [Hz]"));
  std::filesystem::remove(path);
}

TEST(TimeDomainModel, ArxDocumentIsRefused) {
  const std::string path = (std::filesystem::temp_directory_path() / "frf_test_arx.json").string();
  std::ofstream(path) << R"({"schema": "valvemap/process-model/1", "model": "arx:2,2,1", "a": [0.5, 0.1]})";
  Expected<TimeDomainModel> model = ReadTimeDomainModel(path);
  ASSERT_FALSE(model.has_value());
  EXPECT_EQ(model.error().message, path +
                                       ": no \"numerator\" and \"denominator\" (an ARX model is discrete: refit a "
                                       "process model, e.g. --model p2d)");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace valvemap

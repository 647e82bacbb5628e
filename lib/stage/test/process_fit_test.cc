// Process models and ARX: synthetic records with known truth, and the Linköping hydraulic
// actuator benchmark (data/external/hydraulic-actuator-sjoberg, see its SOURCE.md).
#include "stage/process_fit.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "stage/arx_model.h"
#include "stage/fit_quality.h"
#include "stage/lti_simulation.h"
#include "tolerance.h"

namespace valvemap {
namespace {

using testing::IsNearAbsolute;
using testing::IsNearRelative;

// Low noise (1 % of the output) on 2000 samples of random steps: parameters to 2 %.
constexpr double kProcessTolerance = 0.02;
// SOURCE.md prints the ARX coefficients to 4 decimals and the RMS and fit % to 4 and 1 digits.
constexpr double kCoefficientTolerance = 5e-5;
constexpr double kRmsTolerance = 5e-5;
constexpr double kFitPctTolerance = 0.05;

// Random steps (a telegraph signal) held for 5..50 samples, fixed seed.
std::vector<double> RandomSteps(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> hold(5, 50);
  std::uniform_real_distribution<double> level(-1.0, 1.0);
  std::vector<double> u;
  while (u.size() < n) u.insert(u.end(), static_cast<std::size_t>(hold(random)), level(random));
  u.resize(n);
  return u;
}

ResponseRecord Synthetic(const LtiResponse& truth, unsigned seed) {
  ResponseRecord record{"synthetic", RandomSteps(2000, seed), {}, 0.01, std::nullopt};
  record.y = SimulateRecord(record, truth);
  std::mt19937 random(seed + 1);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (double& y : record.y) y += noise(random);
  return record;
}

TEST(ProcessFitTest, FirstOrderPlusDeadTime) {
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p1d");
  ASSERT_TRUE(spec.has_value());
  const double gain = 2.0, tau = 0.3, delay = 0.135, offset = 0.4;
  const ResponseRecord record = Synthetic({{{gain}, {tau, 1.0}}, delay, offset}, 3);
  const Expected<ProcessFit> fit = FitProcessModel({record}, *spec);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  const std::vector<double>& p = fit->model.parameters;  // gain, tp1_s, delay_s, offset
  EXPECT_TRUE(IsNearRelative(p[0], gain, kProcessTolerance, "gain"));
  EXPECT_TRUE(IsNearRelative(p[1], tau, kProcessTolerance, "tp1 [s]"));
  EXPECT_TRUE(IsNearRelative(p[2], delay, kProcessTolerance, "delay [s]"));
  EXPECT_TRUE(IsNearRelative(p[3], offset, kProcessTolerance, "offset"));
}

TEST(ProcessFitTest, UnderdampedPair) {
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("P2U");
  ASSERT_TRUE(spec.has_value());
  const double gain = -1.5, tw = 0.08, zeta = 0.3;
  const ResponseRecord record = Synthetic({{{gain}, {tw * tw, 2.0 * zeta * tw, 1.0}}, 0.0, 0.0}, 5);
  const Expected<ProcessFit> fit = FitProcessModel({record}, *spec);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  const std::vector<double>& p = fit->model.parameters;  // gain, tw_s, zeta, offset
  EXPECT_TRUE(IsNearRelative(p[0], gain, kProcessTolerance, "gain"));
  EXPECT_TRUE(IsNearRelative(p[1], tw, kProcessTolerance, "tw [s]"));
  EXPECT_TRUE(IsNearRelative(p[2], zeta, kProcessTolerance, "zeta"));
  EXPECT_GT(fit->fit.overall.fit_pct, 95.0);
}

TEST(ProcessFitTest, FlatInputIsBadInput) {
  ResponseRecord record{"flat.csv", std::vector<double>(100, 1.0), std::vector<double>(100, 0.0), 0.01, std::nullopt};
  record.y[50] = 1.0;
  const Expected<ProcessFit> fit = FitProcessModel({record}, {});
  ASSERT_FALSE(fit.has_value());
  EXPECT_EQ(fit.error().message, "flat.csv: the input is flat (no excitation), nothing to identify");
}

TEST(ProcessFitTest, SpecNamesRoundTrip) {
  for (const char* name : {"p1", "p1d", "p2", "p2ud", "p2z", "p3", "p3ud", "p3zd"}) {
    const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString(name);
    ASSERT_TRUE(spec.has_value()) << name;
    EXPECT_EQ(spec->ToString(), name);
  }
  EXPECT_FALSE(ProcessModelSpecFromString("p1u").has_value());
  EXPECT_FALSE(ProcessModelSpecFromString("p4").has_value());
}

struct Actuator {
  std::vector<double> u, p;
};

Actuator ReadActuator() {
  std::ifstream file(std::string(VALVEMAP_SOURCE_DIR) + "/data/external/hydraulic-actuator-sjoberg/actuator.csv");
  Actuator data;
  std::string line;
  std::getline(file, line);  // k,u,p,x
  while (std::getline(file, line)) {
    std::stringstream cells(line);
    std::string k, u, p;
    std::getline(cells, k, ',');
    std::getline(cells, u, ',');
    std::getline(cells, p, ',');
    data.u.push_back(std::stod(u));
    data.p.push_back(std::stod(p));
  }
  return data;
}

TEST(ArxTest, ActuatorBenchmarkReproducesTheReferenceNumbers) {
  const Actuator data = ReadActuator();
  ASSERT_EQ(data.u.size(), 1024u);
  const std::span<const double> u_est(data.u.data(), 512), p_est(data.p.data(), 512);
  const ArxOrders orders{3, 2, 1};
  // SOURCE.md: y(t) = 1.6279 y(t-1) - 0.4830 y(t-2) - 0.2048 y(t-3) - 0.6765 u(t-1) + 0.5774 u(t-2).
  const Expected<ArxModel> plain = FitArx(u_est, p_est, orders, false);
  ASSERT_TRUE(plain.has_value());
  const double a[] = {-1.6279, 0.4830, 0.2048}, b[] = {-0.6765, 0.5774};
  const char* a_names[] = {"a1", "a2", "a3"};
  const char* b_names[] = {"b1", "b2"};
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(IsNearAbsolute(plain->a[i], a[i], kCoefficientTolerance, a_names[i]));
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(IsNearAbsolute(plain->b[i], b[i], kCoefficientTolerance, b_names[i]));

  // With a constant: simulation RMS 0.9519 and fit 39.9 % on samples 513..1024, run from the start.
  const Expected<ArxModel> with_constant = FitArx(u_est, p_est, orders, true);
  ASSERT_TRUE(with_constant.has_value());
  const std::vector<double> simulated = with_constant->Simulate(data.u, data.p);
  const FitQuality validation =
      EvaluateFit(std::span<const double>(data.p).subspan(512), std::span<const double>(simulated).subspan(512));
  EXPECT_TRUE(IsNearAbsolute(validation.rms, 0.9519, kRmsTolerance, "validation simulation RMS"));
  EXPECT_TRUE(IsNearAbsolute(validation.fit_pct, 39.9, kFitPctTolerance, "validation fit [%]"));
}

}  // namespace
}  // namespace valvemap

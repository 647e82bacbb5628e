// Figures derived from a fitted process model against their closed forms for a first-order
// model K e^{-Td s} / (T1 s + 1): the pole is 1/T1, the -3 dB frequency 1/(2 pi T1), and by the
// delta method their standard errors are SE(T1) / T1^2 and SE(T1) / (2 pi T1^2).
#include "frf/model_figures.h"

#include <gtest/gtest.h>

#include <numbers>

#include "stage/process_fit.h"
#include "tolerance.h"

namespace valvemap {
namespace {

// Central differences of a smooth figure against the exact derivative: 1e-6 relative.
constexpr double kDeltaMethodTolerance = 1e-6;

TEST(ModelFiguresTest, FirstOrderFiguresAreTheTimeConstantsClosedForms) {
  ResponseRecord record{"step", std::vector<double>(400, 0.0), {}, 0.01, std::nullopt};
  std::fill(record.u.begin() + 50, record.u.end(), 1.0);
  record.y = SimulateRecord(record, {{{2.0}, {0.3, 1.0}}, 0.05, 0.4});
  for (std::size_t k = 0; k < record.y.size(); ++k) record.y[k] += 0.01 * std::sin(1.7 * static_cast<double>(k * k));
  const Expected<ProcessModelSpec> spec = ProcessModelSpecFromString("p1d");
  ASSERT_TRUE(spec.has_value());
  const Expected<ProcessFit> fit = FitProcessModel({record}, *spec);
  ASSERT_TRUE(fit.has_value() && fit->fit.uncertainty);
  const double t1 = fit->model.parameters[1], se = fit->fit.uncertainty->standard_errors[1];
  const std::vector<DerivedFigure> figures = ProcessModelFigures(*fit, record.ts_s);
  ASSERT_EQ(figures.size(), 3u);  // the pole, -3 dB and -90 deg (the delay makes the phase reach it)
  EXPECT_EQ(figures[0].name, "dominant_pole_rad_s");
  EXPECT_TRUE(testing::IsNearRelative(figures[0].value, 1.0 / t1, 1e-12, "pole"));
  ASSERT_TRUE(figures[0].standard_error.has_value());
  EXPECT_TRUE(testing::IsNearRelative(*figures[0].standard_error, se / (t1 * t1), kDeltaMethodTolerance, "pole SE"));
  EXPECT_EQ(figures[1].name, "bandwidth_3db_hz");
  const double two_pi = 2.0 * std::numbers::pi;
  EXPECT_TRUE(testing::IsNearRelative(figures[1].value, 1.0 / (two_pi * t1), 1e-6, "-3 dB"));  // bisection
  ASSERT_TRUE(figures[1].standard_error.has_value());
  EXPECT_TRUE(testing::IsNearRelative(*figures[1].standard_error, se / (two_pi * t1 * t1), 1e-3, "-3 dB SE"));
  ASSERT_TRUE(figures[1].half_width_95.has_value());
  EXPECT_TRUE(testing::IsNearRelative(*figures[1].half_width_95,
                                      StudentT975(fit->fit.uncertainty->dof) * *figures[1].standard_error, 1e-12,
                                      "-3 dB half width"));
}

}  // namespace
}  // namespace valvemap

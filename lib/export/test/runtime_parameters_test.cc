// The monotone branch the exported inverse uses (MonotoneSpoolRange), checked against finite
// differences of the model's own flow (eq 3.8), not against the analytic slope it uses.
#include "export/runtime_parameters.h"

#include <gtest/gtest.h>

#include "orifice/thesis_coefficients.h"
#include "tolerance.h"

namespace valvemap {
namespace {

// Relative step of the central difference, and how far either side of a branch end the sign
// of dQ/dx is checked (well above the bisection's 1e-15 x_max resolution).
constexpr double kDifferenceStep = 1e-9;
constexpr double kBoundaryProbe = 1e-6;

double FiniteDifferenceSlope(const ModifiedOrifice& model, double x, double dp) {
  const double h = kDifferenceStep * model.domain.x_max_m;
  return (model.Flow(x + h, dp) - model.Flow(x - h, dp)) / (2 * h);
}

bool RisingAtBothPressures(const ModifiedOrifice& model, double x) {
  return FiniteDifferenceSlope(model, x, model.domain.dp_min_Pa) > 0 &&
         FiniteDifferenceSlope(model, x, model.domain.dp_max_Pa) > 0;
}

TEST(MonotoneSpoolRange, WholeDomainForTheThesisMap) {
  ModifiedOrifice model;
  model.c = thesis::kOptimizedCoefficients;
  model.domain = {0.0, 4e-3, 0.5e6, 7e6, 0.0, 6e-4};
  const auto range = MonotoneSpoolRange(model);
  EXPECT_EQ(range[0], 0.0);
  EXPECT_EQ(range[1], 4e-3);
}

TEST(MonotoneSpoolRange, SkipsAFallingStretchNearClosureOutsideTheData) {
  // A map fitted to openings 1..3 mm (bundled simulated data): K = C4 + C5 e^{C6 x} < 0 near
  // x = 0, so Q first falls; the inverse must use the rising branch that covers the data.
  ModifiedOrifice model;
  model.c = {1.0079018877477987e-13, 7.4202893329018229e-10,  -4517.6906793503176,
             9.5716391482244994e-05, -0.00048735737428822384, -1213.7924792518438};
  model.domain = {0.99984e-3, 3.0001e-3, 714102.6, 6383191.5, 8.3e-6, 6.16e-4};
  const auto [lo, hi] = MonotoneSpoolRange(model);
  EXPECT_GT(lo, 0.0);
  EXPECT_LT(lo, model.domain.x_min_m * 1.1);  // covers all but the first 10 % of the data
  EXPECT_EQ(hi, model.domain.x_max_m);
  EXPECT_TRUE(RisingAtBothPressures(model, lo * (1 + kBoundaryProbe)));
  EXPECT_FALSE(RisingAtBothPressures(model, lo * (1 - kBoundaryProbe)));
}

}  // namespace
}  // namespace valvemap

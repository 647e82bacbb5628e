// Standard errors and 95 % intervals of the valve map's C1..C6 (eq 3.8) against Monte Carlo
// truth: 200 seeded realisations of the synthetic static-flow grid (orifice/test/synthetic_flow.h,
// truth the thesis set S_optimized, 1.5 % meter noise, no spikes), each fitted.
#include <gtest/gtest.h>

#include "monte_carlo.h"
#include "orifice/orifice_fit.h"
#include "orifice/test/synthetic_flow.h"

namespace valvemap {
namespace {

using testing::CoverageRow;
using testing::ExpectCalibrated;

// Small data sets: the 14 x 9 grid, each point read twice (252 samples).
constexpr std::size_t kReadingsPerPoint = 2;

TEST(OrificeFitUncertaintyTest, CoefficientsUnderMeterNoise) {
  testing::SyntheticFlowOptions truth;
  truth.spike_probability = 0.0;  // Gaussian noise only: the covariance alone is tested
  const std::size_t samples = kReadingsPerPoint * truth.x_m.size() * truth.dp_Pa.size();
  const char* names[] = {"C1 [m^2/(s Pa^1.5)]", "C2 [m^2/(s Pa^1.5)]", "C3 [1/m]",
                         "C4 [m^2/(s Pa^0.5)]", "C5 [m^2/(s Pa^0.5)]", "C6 [1/m]"};
  std::vector<CoverageRow> rows;
  for (int i = 0; i < 6; ++i) rows.push_back({names[i], truth.truth[i], {}, {}, 0});
  for (int k = 0; k < testing::kMonteCarloRealisations; ++k) {
    truth.seed = 2033 + static_cast<std::uint64_t>(k);
    const Expected<OrificeFit> fit =
        FitModifiedOrifice(testing::MakeSyntheticSamples(truth, samples), OrificeFitOptions{});
    EXPECT_TRUE(fit.has_value() && fit->summary.IsSolutionUsable())
        << (fit ? fit->summary.message : fit.error().message);
    if (!fit || !fit->covariance) continue;
    EXPECT_EQ(fit->dof, static_cast<double>(samples) - 6.0);  // N less the six coefficients
    for (int i = 0; i < 6; ++i) rows[i].Add(fit->model.c[i], fit->standard_error[i], fit->half_width_95[i]);
  }
  ExpectCalibrated(rows, "map, 1.5 % noise");
}

}  // namespace
}  // namespace valvemap

// Monte Carlo calibration of reported uncertainty, one helper for every fit family: over seeded
// noise realisations of simulated data with a known truth, the spread of the estimates must match
// the mean reported standard error and the reported 95 % intervals must cover the truth at their
// nominal rate (docs/uncertainty.md holds the table these tests print).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace valvemap::testing {

// The acceptance bands (docs/uncertainty.md): a 95 % interval covers the truth in 90-98 % of
// 200 realisations (binomial sd 1.5 points at 95 %), spread / mean SE within 0.8-1.25 (the
// sample sd of 200 is itself known to 5 %).
inline constexpr int kMonteCarloRealisations = 200;
inline constexpr double kMinCoverage = 0.90, kMaxCoverage = 0.98;
inline constexpr double kMinSpreadRatio = 0.8, kMaxSpreadRatio = 1.25;

// Adds stationary noise of standard deviation `sd` to `signal`: white Gaussian for
// ar_coefficient 0, else AR(1) e_k = rho e_{k-1} + w_k, its innovations w scaled by
// sqrt(1 - rho^2) so that the marginal sd stays `sd`, the first sample drawn from that marginal.
inline void AddAr1Noise(std::span<double> signal, double sd, double ar_coefficient, std::mt19937& random) {
  std::normal_distribution<double> white(0.0, sd * std::sqrt(1.0 - ar_coefficient * ar_coefficient));
  double e = std::normal_distribution<double>(0.0, sd)(random);
  for (double& value : signal) {
    value += e;
    e = ar_coefficient * e + white(random);
  }
}

// One parameter over the realisations: its estimates, reported standard errors and how often
// the reported 95 % interval (estimate +- half width) held the truth.
struct CoverageRow {
  std::string name;  // with its unit, as printed: "tau [s]"
  double truth = 0.0;
  std::vector<double> estimates, errors;
  int covered = 0;

  void Add(double estimate, double se, double half_width_95) {
    estimates.push_back(estimate);
    errors.push_back(se);
    if (std::abs(estimate - truth) <= half_width_95) ++covered;
  }
  // Sample standard deviation of the estimates over the mean reported standard error.
  double SpreadRatio() const {
    const double n = static_cast<double>(estimates.size());
    double mean = 0.0;
    for (double x : estimates) mean += x / n;
    double squares = 0.0;
    for (double x : estimates) squares += (x - mean) * (x - mean);
    return std::sqrt(squares / (n - 1.0)) / MeanError();
  }
  double MeanError() const {
    double sum = 0.0;
    for (double se : errors) sum += se;
    return sum / static_cast<double>(errors.size());
  }
  double Coverage() const { return static_cast<double>(covered) / static_cast<double>(estimates.size()); }
};

// Prints one table row per parameter ("| label | name | ratio | coverage % | realisations |
// mean SE |")
// and checks every row against the bands; `realisations` is the number attempted, so a fit that
// failed on some realisation fails the test here too.
inline void PrintCoverage(const CoverageRow& row, const std::string& label) {
  std::cout << "| " << label << " | " << row.name << " | " << row.SpreadRatio() << " | " << 100.0 * row.Coverage()
            << " % | " << row.estimates.size() << " | " << row.MeanError() << " |\n";
}

inline void ExpectCalibrated(const std::vector<CoverageRow>& rows, const std::string& label,
                             int realisations = kMonteCarloRealisations) {
  for (const CoverageRow& row : rows) {
    PrintCoverage(row, label);
    EXPECT_EQ(static_cast<int>(row.estimates.size()), realisations) << label << " " << row.name;
    EXPECT_GE(row.SpreadRatio(), kMinSpreadRatio) << label << " " << row.name;
    EXPECT_LE(row.SpreadRatio(), kMaxSpreadRatio) << label << " " << row.name;
    EXPECT_GE(row.Coverage(), kMinCoverage) << label << " " << row.name;
    EXPECT_LE(row.Coverage(), kMaxCoverage) << label << " " << row.name;
  }
}

}  // namespace valvemap::testing

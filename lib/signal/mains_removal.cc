#include "signal/mains_removal.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "base/error.h"

namespace valvemap {
namespace {

struct HumFit {
  double frequency_Hz = 0.0;
  int harmonics = 0;
  Eigen::VectorXd coefficients;
  Eigen::MatrixXd design;
  double residual = 0.0;
};

HumFit FitHum(std::span<const double> signal, double ts_s, const std::vector<std::vector<double>>& nuisance,
              double frequency_Hz, int harmonics) {
  const auto n = static_cast<Eigen::Index>(signal.size());
  const double nyquist = 0.5 / ts_s;
  int usable = 0;
  while (usable < harmonics && (usable + 1) * frequency_Hz < 0.95 * nyquist) ++usable;
  HumFit fit{frequency_Hz, usable, {}, {}, 0.0};
  const auto extra = static_cast<Eigen::Index>(nuisance.size()) + 1;
  fit.design.resize(n, 2 * usable + extra);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * ts_s;
    for (int h = 1; h <= usable; ++h) {
      const double phase = 2.0 * std::numbers::pi * h * frequency_Hz * t;
      fit.design(i, 2 * (h - 1)) = std::sin(phase);
      fit.design(i, 2 * (h - 1) + 1) = std::cos(phase);
    }
    for (std::size_t j = 0; j < nuisance.size(); ++j) {
      fit.design(i, 2 * usable + static_cast<Eigen::Index>(j)) = nuisance[j][static_cast<std::size_t>(i)];
    }
    fit.design(i, 2 * usable + extra - 1) = 1.0;
  }
  const Eigen::Map<const Eigen::VectorXd> y(signal.data(), n);
  fit.coefficients = fit.design.colPivHouseholderQr().solve(y);
  fit.residual = (fit.design * fit.coefficients - y).squaredNorm();
  return fit;
}

}  // namespace

Expected<void> MainsRemovalOptions::Validate() const {
  if (frequency_Hz && !(*frequency_Hz > 0.0)) return UsageError("mains frequency must be positive");
  if (harmonics < 1) return UsageError("mains harmonics must be at least 1");
  return {};
}

Expected<MainsEstimate> RemoveMains(std::span<double> signal, double ts_s,
                                    const std::vector<std::vector<double>>& nuisance,
                                    const MainsRemovalOptions& options) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  VALVEMAP_CHECK(ts_s > 0.0);
  for (const auto& column : nuisance) VALVEMAP_CHECK(column.size() == signal.size());
  std::vector<double> candidates;
  if (options.frequency_Hz) {
    candidates = {*options.frequency_Hz};
  } else {
    candidates = {50.0, 60.0};
  }
  const double duration = ts_s * static_cast<double>(signal.size());
  std::optional<HumFit> best;
  for (double frequency : candidates) {
    if (duration < 1.0 / frequency) {
      return BadInput("record of " + std::to_string(duration) + " s is shorter than one mains period (" +
                      std::to_string(frequency) + " Hz): mains removal needs at least one period");
    }
    if (frequency >= 0.95 * 0.5 / ts_s) {
      return BadInput("sampling at " + std::to_string(1.0 / ts_s) + " Hz cannot resolve mains at " +
                      std::to_string(frequency) + " Hz");
    }
    HumFit fit = FitHum(signal, ts_s, nuisance, frequency, options.harmonics);
    if (!best || fit.residual < best->residual) best = std::move(fit);
  }
  MainsEstimate estimate;
  estimate.frequency_Hz = best->frequency_Hz;
  const Eigen::Index hum_columns = 2 * best->harmonics;
  const Eigen::VectorXd hum = best->design.leftCols(hum_columns) * best->coefficients.head(hum_columns);
  for (int h = 0; h < best->harmonics; ++h) {
    estimate.amplitudes.push_back(std::hypot(best->coefficients(2 * h), best->coefficients(2 * h + 1)));
  }
  for (std::size_t i = 0; i < signal.size(); ++i) signal[i] -= hum(static_cast<Eigen::Index>(i));
  estimate.removed_rms = std::sqrt(hum.squaredNorm() / static_cast<double>(signal.size()));
  return estimate;
}

}  // namespace valvemap

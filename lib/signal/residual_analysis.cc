#include "signal/residual_analysis.h"

#include <cmath>
#include <numeric>

namespace valvemap {
namespace {

constexpr double kWhite99 = 2.5758293035489004;  // the normal distribution's 0.995 quantile

std::vector<double> MeanRemoved(std::span<const double> values) {
  const double mean =
      values.empty() ? 0.0 : std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  std::vector<double> out(values.begin(), values.end());
  for (double& v : out) v -= mean;
  return out;
}

// sum_t a(t) b(t + lag) over one record (lag may be negative).
double LaggedSum(const std::vector<double>& a, const std::vector<double>& b, int lag) {
  double sum = 0.0;
  const auto n = static_cast<long>(a.size());
  for (long t = std::max(0L, -static_cast<long>(lag)); t < n && t + lag < n; ++t) {
    sum += a[static_cast<std::size_t>(t)] * b[static_cast<std::size_t>(t + lag)];
  }
  return sum;
}

void MarkFailing(Correlogram* c) {
  for (std::size_t i = 0; i < c->lags.size(); ++i) {
    if (std::abs(c->values[i]) > c->bound_99) c->failing_lags.push_back(c->lags[i]);
  }
}

}  // namespace

ResidualAnalysis AnalyseResiduals(const std::vector<std::span<const double>>& residuals,
                                  const std::vector<std::span<const double>>& inputs, int max_lag) {
  std::vector<std::vector<double>> e, u;
  double ee = 0.0, uu = 0.0;
  ResidualAnalysis analysis;
  for (std::size_t r = 0; r < residuals.size(); ++r) {
    e.push_back(MeanRemoved(residuals[r]));
    u.push_back(MeanRemoved(inputs[r]));
    ee += LaggedSum(e.back(), e.back(), 0);
    uu += LaggedSum(u.back(), u.back(), 0);
    analysis.samples += static_cast<double>(residuals[r].size());
  }
  const double bound = analysis.samples > 0.0 ? kWhite99 / std::sqrt(analysis.samples) : 0.0;
  analysis.whiteness.bound_99 = bound;
  analysis.cross_correlation.bound_99 = bound;
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    double eu = 0.0, e_lag = 0.0;
    for (std::size_t r = 0; r < e.size(); ++r) {
      eu += LaggedSum(u[r], e[r], lag);
      if (lag > 0) e_lag += LaggedSum(e[r], e[r], lag);
    }
    analysis.cross_correlation.lags.push_back(lag);
    analysis.cross_correlation.values.push_back(ee > 0.0 && uu > 0.0 ? eu / std::sqrt(ee * uu) : 0.0);
    if (lag > 0) {
      analysis.whiteness.lags.push_back(lag);
      analysis.whiteness.values.push_back(ee > 0.0 ? e_lag / ee : 0.0);
    }
  }
  MarkFailing(&analysis.whiteness);
  MarkFailing(&analysis.cross_correlation);
  return analysis;
}

}  // namespace valvemap

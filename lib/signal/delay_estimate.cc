#include "signal/delay_estimate.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <string>
#include <unsupported/Eigen/FFT>

namespace valvemap {
namespace {

// Largest relative deviation of one time step from the mean step accepted as uniform sampling.
constexpr double kUniformStepTolerance = 0.01;
// Drop of the correlation coefficient from its peak that bounds the lags the sub-sample parabola
// is fitted to (0.05: about +-0.3 rad of the dominant period, where a cosine is a parabola to
// 1 %).
constexpr double kPeakFitDrop = 0.05;

std::vector<double> MeanRemoved(std::span<const double> values) {
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  std::vector<double> centred(values.size());
  std::transform(values.begin(), values.end(), centred.begin(), [mean](double v) { return v - mean; });
  return centred;
}

double Energy(const std::vector<double>& values) {
  return std::inner_product(values.begin(), values.end(), values.begin(), 0.0);
}

}  // namespace

Expected<double> UniformSamplePeriod(std::span<const double> t_s, const std::string& source) {
  if (t_s.size() < 2) {
    return BadInput(source + ": expected at least 2 samples for delay estimation, got " + std::to_string(t_s.size()));
  }
  const double period = (t_s.back() - t_s.front()) / static_cast<double>(t_s.size() - 1);
  double shortest = std::numeric_limits<double>::infinity();
  double longest = 0.0;
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    shortest = std::min(shortest, t_s[i] - t_s[i - 1]);
    longest = std::max(longest, t_s[i] - t_s[i - 1]);
  }
  if (longest - period > kUniformStepTolerance * period || period - shortest > kUniformStepTolerance * period) {
    return BadInput(source + ": expected uniform sampling for delay estimation (steps from " +
                    std::to_string(shortest) + " s to " + std::to_string(longest) + " s)");
  }
  return period;
}

Expected<DelayEstimate> EstimateDelay(std::span<const double> reference, std::span<const double> delayed,
                                      double sample_period_s, double max_delay_s) {
  VALVEMAP_CHECK(reference.size() == delayed.size());
  const std::size_t n = reference.size();
  const long max_lag = std::lround(max_delay_s / sample_period_s);
  if (max_lag < 1) {
    return BadInput("delay search range " + std::to_string(max_delay_s) + " s is shorter than one sample period (" +
                    std::to_string(sample_period_s) + " s)");
  }
  if (n < static_cast<std::size_t>(4 * max_lag + 4)) {
    return BadInput("expected at least " + std::to_string(4 * max_lag + 4) + " samples to search delays up to " +
                    std::to_string(max_delay_s) + " s, got " + std::to_string(n));
  }
  const std::vector<double> a = MeanRemoved(reference);
  const std::vector<double> b = MeanRemoved(delayed);
  if (!(Energy(a) > 0.0 && Energy(b) > 0.0)) {
    return BadInput("a constant signal has no delay to estimate");
  }

  // Zero-padded to a power of two >= 2n so the circular correlation equals the linear one.
  std::size_t size = 1;
  while (size < 2 * n) size <<= 1;
  std::vector<double> padded_a(size, 0.0);
  std::vector<double> padded_b(size, 0.0);
  std::copy(a.begin(), a.end(), padded_a.begin());
  std::copy(b.begin(), b.end(), padded_b.begin());
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum_a;
  std::vector<std::complex<double>> spectrum_b;
  fft.fwd(spectrum_a, padded_a);
  fft.fwd(spectrum_b, padded_b);
  for (std::size_t i = 0; i < spectrum_a.size(); ++i) {
    spectrum_b[i] *= std::conj(spectrum_a[i]);
  }
  std::vector<double> circular;
  fft.inv(circular, spectrum_b);
  // circular[k mod size] = sum_i a(i) b(i + k) over the overlap of the two signals at lag k,
  // normalised by the energies of the two overlapping parts (prefix sums): the correlation
  // coefficient of the overlap, so the shrinking overlap does not pull the peak of a slow signal.
  std::vector<double> energy_a(n + 1, 0.0);
  std::vector<double> energy_b(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    energy_a[i + 1] = energy_a[i] + a[i] * a[i];
    energy_b[i + 1] = energy_b[i] + b[i] * b[i];
  }
  const auto correlation = [&](long k) {
    const std::size_t shift = static_cast<std::size_t>(std::labs(k));
    const double overlap_a = k >= 0 ? energy_a[n - shift] : energy_a[n] - energy_a[shift];
    const double overlap_b = k >= 0 ? energy_b[n] - energy_b[shift] : energy_b[n - shift];
    const std::size_t index = static_cast<std::size_t>((k + static_cast<long>(size)) % static_cast<long>(size));
    return circular[index] / std::sqrt(overlap_a * overlap_b);
  };
  long best = -max_lag;
  for (long k = -max_lag; k <= max_lag; ++k) {
    if (correlation(k) > correlation(best)) best = k;
  }
  // Sub-sample refinement: least-squares parabola through the peak's neighbourhood, the lags
  // within kPeakFitDrop of the peak correlation (at least one either side). Three points would
  // do for a sharp peak, but a slow signal's peak is flat over many lags and three points would
  // follow the noise instead of the peak.
  double offset = 0.0;
  long width = 1;
  while (width < max_lag && correlation(best - width) >= correlation(best) - kPeakFitDrop &&
         correlation(best + width) >= correlation(best) - kPeakFitDrop) {
    ++width;
  }
  const long first = std::max(-max_lag, best - width);
  const long last = std::min(max_lag, best + width);
  if (last - first >= 2) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::Zero();
    for (long k = first; k <= last; ++k) {
      const double u = static_cast<double>(k - best);
      const Eigen::Vector3d basis(1.0, u, u * u);
      normal += basis * basis.transpose();
      right += basis * correlation(k);
    }
    const Eigen::Vector3d parabola = normal.ldlt().solve(right);
    // Vertex of c0 + c1 u + c2 u^2, kept inside the fitted lags.
    if (parabola[2] < 0.0) {
      offset = std::clamp(-parabola[1] / (2.0 * parabola[2]), static_cast<double>(first - best),
                          static_cast<double>(last - best));
    }
  }
  DelayEstimate estimate;
  estimate.lag_samples = static_cast<double>(best) + offset;
  estimate.delay_s = estimate.lag_samples * sample_period_s;
  estimate.correlation = correlation(best);
  estimate.at_search_limit = std::labs(best) == max_lag;
  return estimate;
}

std::vector<double> AdvanceBySamples(std::span<const double> values, double lag_samples) {
  const std::size_t n = values.size();
  std::vector<double> advanced(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i) {
    const double position = static_cast<double>(i) + lag_samples;
    if (position < 0.0 || position > static_cast<double>(n - 1)) continue;
    const std::size_t below = static_cast<std::size_t>(position);
    const double fraction = position - static_cast<double>(below);
    advanced[i] = below + 1 < n ? values[below] + fraction * (values[below + 1] - values[below]) : values[below];
  }
  return advanced;
}

}  // namespace valvemap
